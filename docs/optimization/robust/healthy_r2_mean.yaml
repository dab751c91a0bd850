# CMA-ES distribution mean after generation 25
# made by: exo-gait optimize-reflex --condition healthy --init runs/reflex/robust/r1.yaml --generations 40 --popsize 16 --seed 22 --duration 8 --variants 12 --init-noise 0.035 --delay-jitter 0.002 --push 10 --aggregate q75 --resample --rel-std 0.03 --out runs/reflex/robust/r2.yaml --json
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/robust/r1.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: 0.005270227015957495
      hip_flexion_r.offset: -0.049866733537889334
      knee_angle_r.offset: 0.027076143085152337
      ankle_angle_r.offset: -0.01883918259860391
      hip_flexion_l.offset: 0.09037167071243858
      knee_angle_l.offset: 0.05089078212486833
      ankle_angle_l.offset: 0.03389614991081098
      stance_load_threshold: 0.02465698324233683
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.9252349580681117
      S11111.tib_ant.L0: 0.4847941288915319
      S11111.tib_ant-soleus.KF: 0.15732545983622243
      S00111.soleus.KF: 2.4195975064445783
      S00111.gastroc.KF: 8.191122489291054
      S00011.vasti.KF: 0.2653568544772245
      S00011.vasti.C0: 0.4346704079212866
      S00011.vasti-knee_angle.pos_max: -0.33220282693069053
      S00011.hamstrings-pelvis_tilt.KP: 1.49861115665827
      S00011.hamstrings-pelvis_tilt.KV: 0.13266334774203514
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.030038196620883563
      S00011.glut_max-pelvis_tilt.KP: 3.056979739138408
      S00011.glut_max-pelvis_tilt.KV: 0.29253830607684234
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.08307012549669104
      S00011.iliopsoas-pelvis_tilt.KP: -4.735766284561773
      S00011.iliopsoas-pelvis_tilt.KV: -1.8851518189316925
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.08043219423633244
      S00100.iliopsoas.C0: 0.8686420793755804
      S00100.glut_max.C0: -0.20045811993210363
      S11000.iliopsoas.KL: 0.6459463068396379
      S11000.iliopsoas.L0: 2.0
      S11000.iliopsoas-pelvis_tilt.KP: 0.24608319710925206
      S11000.iliopsoas-pelvis_tilt.KV: 0.21677784584982243
      S11000.iliopsoas-pelvis_tilt.P0: -0.04747889832543116
      S11000.iliopsoas-hamstrings.KL: -0.1535268218401023
      S11000.iliopsoas-hamstrings.L0: 1.2719459688324315
      S11000.hamstrings.KF: 0.16014279151629368
      S11000.glut_max.KF: 1.019164433516163
