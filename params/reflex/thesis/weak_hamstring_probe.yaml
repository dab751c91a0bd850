# exo_gait reflex parameters for condition 'weak_hamstring', CMA-ES generation 33, score 4.0721
# {"fall": 0.0, "speed": 0.0, "effort": 1.1556, "grf": 1.5705, "knee_limit": 1.081, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "total": 3.807, "fell": 0.0, "proximity": 0.2651}
# made by: exo-gait optimize-reflex --condition weak_hamstring --objective patient --init params/reflex/thesis/stageA.yaml --proximity 1 --proximity-to params/reflex/thesis/stageA.yaml --popsize 16 --variants 1 --rel-std 0.1 --generations 150 --duration 10 --seed 3 --nthread 2 --out params/reflex/thesis/weak_hamstring_probe.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageA.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08275172348412013
      hip_flexion_r.offset: 0.0020432723976710927
      knee_angle_r.offset: 0.049501893665869746
      ankle_angle_r.offset: 0.1076500200857405
      hip_flexion_l.offset: -0.083854984300925
      knee_angle_l.offset: 0.00795682435592561
      ankle_angle_l.offset: 0.011838177166275766
      stance_load_threshold: 0.05956258175721588
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.177631640022686
      S11111.tib_ant.L0: 0.4685300499614149
      S11111.tib_ant-soleus.KF: -0.3804539531488016
      S00111.soleus.KF: 1.237505114033263
      S00111.gastroc.KF: 1.867487821355415
      S00011.vasti.KF: 1.1161861726520241
      S00011.vasti.C0: 0.13477089713084903
      S00011.vasti-knee_angle.pos_max: -0.2550552709761776
      S00011.hamstrings-pelvis_tilt.KP: 2.3718168378237166
      S00011.hamstrings-pelvis_tilt.KV: 0.5535438898000725
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: 0.02833793412011342
      S00011.glut_max-pelvis_tilt.KP: 3.192991335984945
      S00011.glut_max-pelvis_tilt.KV: 0.962184694833107
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.002519543631718451
      S00011.iliopsoas-pelvis_tilt.KP: -1.5609075851207215
      S00011.iliopsoas-pelvis_tilt.KV: -0.42633808231809456
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.10238957692093051
      S00100.iliopsoas.C0: 0.6458808236589897
      S00100.glut_max.C0: -0.062049029210143145
      S11000.iliopsoas.KL: 0.4704970078666871
      S11000.iliopsoas.L0: 0.4926355592746436
      S11000.iliopsoas-pelvis_tilt.KP: 1.1146271921118407
      S11000.iliopsoas-pelvis_tilt.KV: 0.06903997001023862
      S11000.iliopsoas-pelvis_tilt.P0: 0.08985943901797465
      S11000.iliopsoas-hamstrings.KL: -0.8161685770271359
      S11000.iliopsoas-hamstrings.L0: 0.645525641509079
      S11000.hamstrings.KF: 0.22812006505256993
      S11000.glut_max.KF: 0.12137228889116355
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
