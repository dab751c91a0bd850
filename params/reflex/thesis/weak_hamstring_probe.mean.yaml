# CMA-ES distribution mean after generation 46
# made by: exo-gait optimize-reflex --condition weak_hamstring --objective patient --init params/reflex/thesis/stageA.yaml --proximity 1 --proximity-to params/reflex/thesis/stageA.yaml --popsize 16 --variants 1 --rel-std 0.1 --generations 150 --duration 10 --seed 3 --nthread 2 --out params/reflex/thesis/weak_hamstring_probe.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageA.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.09273378905064328
      hip_flexion_r.offset: 0.02984649653699254
      knee_angle_r.offset: 0.024339876024383117
      ankle_angle_r.offset: 0.11947936696899147
      hip_flexion_l.offset: -0.06399903920002302
      knee_angle_l.offset: 0.05147922879874968
      ankle_angle_l.offset: 0.023866301649453116
      stance_load_threshold: 0.06748366393986133
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.22412903443553361
      S11111.tib_ant.L0: 0.4793806108892142
      S11111.tib_ant-soleus.KF: -0.19648274999647078
      S00111.soleus.KF: 1.0554974451528898
      S00111.gastroc.KF: 1.9511903474798584
      S00011.vasti.KF: 1.1526726398356621
      S00011.vasti.C0: 0.16627993825805906
      S00011.vasti-knee_angle.pos_max: -0.2603237376284253
      S00011.hamstrings-pelvis_tilt.KP: 1.9921743967290249
      S00011.hamstrings-pelvis_tilt.KV: 0.600060793080996
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: 0.005862572044856615
      S00011.glut_max-pelvis_tilt.KP: 3.4730123945555538
      S00011.glut_max-pelvis_tilt.KV: 1.2845253546129998
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.047270880986060235
      S00011.iliopsoas-pelvis_tilt.KP: -1.4511930878584196
      S00011.iliopsoas-pelvis_tilt.KV: -0.22688831544204596
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.1284648593942827
      S00100.iliopsoas.C0: 0.6509012609850418
      S00100.glut_max.C0: -0.05908819575006735
      S11000.iliopsoas.KL: 0.5186059147570887
      S11000.iliopsoas.L0: 0.6055187082347329
      S11000.iliopsoas-pelvis_tilt.KP: 1.1429280441617562
      S11000.iliopsoas-pelvis_tilt.KV: 0.05034602596560522
      S11000.iliopsoas-pelvis_tilt.P0: 0.09397343708235556
      S11000.iliopsoas-hamstrings.KL: -0.8048494711989098
      S11000.iliopsoas-hamstrings.L0: 0.47115383788581566
      S11000.hamstrings.KF: 0.23701855116130216
      S11000.glut_max.KF: 0.04857949591006505
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
