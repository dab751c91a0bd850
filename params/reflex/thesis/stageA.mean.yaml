# CMA-ES distribution mean after generation 204
# made by: exo-gait optimize-reflex --condition healthy --objective patient --model short_hamstring --model weak_hamstring --model weak_iliopsoas --model-weight 1 --init params/reflex/healthy.yaml --popsize 24 --variants 1 --rel-std 0.1 --generations 400 --duration 10 --seed 2 --nthread 2 --out params/reflex/thesis/stageA.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/healthy.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.037919846958636275
      hip_flexion_r.offset: -0.02420536841213674
      knee_angle_r.offset: 0.015329698993006114
      ankle_angle_r.offset: 0.11376122724674832
      hip_flexion_l.offset: -0.073746107539095
      knee_angle_l.offset: 0.03824650707222276
      ankle_angle_l.offset: 0.04511706343612947
      stance_load_threshold: 0.06858756845278133
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.495654119123051
      S11111.tib_ant.L0: 0.5327784110865043
      S11111.tib_ant-soleus.KF: -0.508611438027184
      S00111.soleus.KF: 1.2258392821534785
      S00111.gastroc.KF: 1.576045632432048
      S00011.vasti.KF: 2.058964383831657
      S00011.vasti.C0: 0.19203393709242922
      S00011.vasti-knee_angle.pos_max: -0.23796195492681668
      S00011.hamstrings-pelvis_tilt.KP: 1.7355343238995795
      S00011.hamstrings-pelvis_tilt.KV: 0.34672929399282193
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.015303530748374608
      S00011.glut_max-pelvis_tilt.KP: 2.454370618428644
      S00011.glut_max-pelvis_tilt.KV: 0.7715139982728125
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.028918204120527403
      S00011.iliopsoas-pelvis_tilt.KP: -1.3277423305604767
      S00011.iliopsoas-pelvis_tilt.KV: -0.6991471408129099
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.11771476953053933
      S00100.iliopsoas.C0: 0.872650065114446
      S00100.glut_max.C0: 0.015517397816007805
      S11000.iliopsoas.KL: 0.40535927377522485
      S11000.iliopsoas.L0: 0.716931631601881
      S11000.iliopsoas-pelvis_tilt.KP: 1.7151395657583297
      S11000.iliopsoas-pelvis_tilt.KV: 0.0254826991853963
      S11000.iliopsoas-pelvis_tilt.P0: 0.03726960144605769
      S11000.iliopsoas-hamstrings.KL: -0.6296370549453307
      S11000.iliopsoas-hamstrings.L0: 0.7759264893516652
      S11000.hamstrings.KF: 0.09973427603615115
      S11000.glut_max.KF: 0.3082871701010089
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
