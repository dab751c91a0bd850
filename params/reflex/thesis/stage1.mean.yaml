# CMA-ES distribution mean after generation 81
# made by: exo-gait optimize-reflex --condition healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --init params/reflex/healthy.yaml --popsize 24 --variants 1 --generations 600 --duration 10 --seed 1 --nthread 2 --out params/reflex/thesis/stage1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/healthy.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07770077155856346
      hip_flexion_r.offset: 0.011510590633691073
      knee_angle_r.offset: -0.06956197425801214
      ankle_angle_r.offset: 0.03166966433532094
      hip_flexion_l.offset: -0.04680117944718543
      knee_angle_l.offset: -0.007754034450727258
      ankle_angle_l.offset: 0.03614171661339683
      stance_load_threshold: 0.1481990582076967
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.5650637613718686
      S11111.tib_ant.L0: 0.670730478810094
      S11111.tib_ant-soleus.KF: -0.27810015728155646
      S00111.soleus.KF: 1.3162407889550907
      S00111.gastroc.KF: 2.0654074588275666
      S00011.vasti.KF: 1.2008739527302899
      S00011.vasti.C0: 0.18925522772174264
      S00011.vasti-knee_angle.pos_max: -0.310052622891767
      S00011.hamstrings-pelvis_tilt.KP: 1.2773061561283674
      S00011.hamstrings-pelvis_tilt.KV: 0.593225654397079
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.03043484335498281
      S00011.glut_max-pelvis_tilt.KP: 1.4153131686736302
      S00011.glut_max-pelvis_tilt.KV: 0.45990759742445164
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.013471897898622819
      S00011.iliopsoas-pelvis_tilt.KP: -1.5228509130033983
      S00011.iliopsoas-pelvis_tilt.KV: -0.8782276177302408
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.14047783590983648
      S00100.iliopsoas.C0: 0.3717339180500767
      S00100.glut_max.C0: -0.06493715303310155
      S11000.iliopsoas.KL: 0.33941003326950125
      S11000.iliopsoas.L0: 0.48294041389444853
      S11000.iliopsoas-pelvis_tilt.KP: 1.2205731818761318
      S11000.iliopsoas-pelvis_tilt.KV: 0.02059420882404558
      S11000.iliopsoas-pelvis_tilt.P0: 0.03560334205360435
      S11000.iliopsoas-hamstrings.KL: -1.019154924790048
      S11000.iliopsoas-hamstrings.L0: 0.7288039958176166
      S11000.hamstrings.KF: 0.45573655360235865
      S11000.glut_max.KF: 0.5889957416431186
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
