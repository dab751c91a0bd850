# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 79, score 98.4475
# {"fall": 0.0, "speed": 15.6341, "effort": 1.2244, "grf": 7.6793, "knee_limit": 1.4833, "asymmetry": 0.0, "ranges": 10.0354, "stance": 0.0, "strike": 0.0, "stride": 14.94, "total": 98.4475, "fell": 0.0, "perturbed": 25.9364, "perturbed.fell": 0.0, "short_hamstring": 6.9492, "short_hamstring.fell": 0.0, "weak_hamstring": 10.4384, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 4.1269, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.0891543586337253
      hip_flexion_r.offset: 0.0043106866797088875
      knee_angle_r.offset: 0.02387177261036172
      ankle_angle_r.offset: 0.13732667835462706
      hip_flexion_l.offset: -0.14219944385244215
      knee_angle_l.offset: 0.0005051595398488842
      ankle_angle_l.offset: -0.008292142848150143
      stance_load_threshold: 0.13377954728409958
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4596559510254897
      S11111.tib_ant.L0: 0.6465540040392135
      S11111.tib_ant-soleus.KF: -0.5720931300007139
      S00111.soleus.KF: 1.174343576290255
      S00111.gastroc.KF: 1.5219362249197388
      S00011.vasti.KF: 2.2825901287200288
      S00011.vasti.C0: 0.2533600310911976
      S00011.vasti-knee_angle.pos_max: -0.3460879537566425
      S00011.hamstrings-pelvis_tilt.KP: 2.310199204114991
      S00011.hamstrings-pelvis_tilt.KV: 0.6698996348135293
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.02315667862285716
      S00011.glut_max-pelvis_tilt.KP: 5.156282045854574
      S00011.glut_max-pelvis_tilt.KV: 0.7139475634062327
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.007788669136915671
      S00011.iliopsoas-pelvis_tilt.KP: -2.614215658628322
      S00011.iliopsoas-pelvis_tilt.KV: -0.3989314277286674
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.3009080087061939
      S00100.iliopsoas.C0: 0.8994317371863169
      S00100.glut_max.C0: -0.06069567712505477
      S11000.iliopsoas.KL: 0.8806896780262374
      S11000.iliopsoas.L0: 0.6479877834365646
      S11000.iliopsoas-pelvis_tilt.KP: 0.7727165263114062
      S11000.iliopsoas-pelvis_tilt.KV: 0.14353641629078304
      S11000.iliopsoas-pelvis_tilt.P0: -0.0015374567380596962
      S11000.iliopsoas-hamstrings.KL: -0.5078991331815155
      S11000.iliopsoas-hamstrings.L0: 0.9867801423248171
      S11000.hamstrings.KF: 0.09458697794517383
      S11000.glut_max.KF: 0.5374795089450267
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
