# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 73, score 362.7439
# {"fall": 0.0, "speed": 0.0, "effort": 1.2194, "grf": 20.3332, "knee_limit": 0.6979, "asymmetry": 0.0, "ranges": 7.2026, "stance": 0.0, "strike": 0.0, "total": 362.7439, "fell": 0.0, "short_hamstring": 166.7433, "short_hamstring.fell": 1.0, "weak_hamstring": 84.8616, "weak_hamstring.fell": 1.0, "weak_iliopsoas": 81.686, "weak_iliopsoas.fell": 1.0}
# made by: exo-gait optimize-reflex --condition healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --init params/reflex/healthy.yaml --popsize 24 --variants 1 --generations 600 --duration 10 --seed 1 --nthread 2 --out params/reflex/thesis/stage1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/healthy.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.074382323706231
      hip_flexion_r.offset: 0.014343484003290639
      knee_angle_r.offset: -0.0687169184604629
      ankle_angle_r.offset: 0.05322889198026595
      hip_flexion_l.offset: -0.038157499945668846
      knee_angle_l.offset: -0.00588817439524543
      ankle_angle_l.offset: 0.03440535258891748
      stance_load_threshold: 0.1468806931414497
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.6334941603009511
      S11111.tib_ant.L0: 0.6684175556069869
      S11111.tib_ant-soleus.KF: -0.2671038801714302
      S00111.soleus.KF: 1.345349596617126
      S00111.gastroc.KF: 2.173428679031418
      S00011.vasti.KF: 1.1690606589219348
      S00011.vasti.C0: 0.18168852030014218
      S00011.vasti-knee_angle.pos_max: -0.31806108129799243
      S00011.hamstrings-pelvis_tilt.KP: 1.1945936151512557
      S00011.hamstrings-pelvis_tilt.KV: 0.5870264316522523
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.024939275125728078
      S00011.glut_max-pelvis_tilt.KP: 1.3950182239289526
      S00011.glut_max-pelvis_tilt.KV: 0.4514639385618936
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.003988868732162018
      S00011.iliopsoas-pelvis_tilt.KP: -1.5604097514366697
      S00011.iliopsoas-pelvis_tilt.KV: -0.8528821965335457
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.14034388389905408
      S00100.iliopsoas.C0: 0.3886160147706476
      S00100.glut_max.C0: -0.06626352757152881
      S11000.iliopsoas.KL: 0.352478538127316
      S11000.iliopsoas.L0: 0.4896412415877979
      S11000.iliopsoas-pelvis_tilt.KP: 1.2948553175196056
      S11000.iliopsoas-pelvis_tilt.KV: 0.011892810275585627
      S11000.iliopsoas-pelvis_tilt.P0: 0.04243521372512899
      S11000.iliopsoas-hamstrings.KL: -0.993596888729007
      S11000.iliopsoas-hamstrings.L0: 0.6550672918201988
      S11000.hamstrings.KF: 0.42412259658129225
      S11000.glut_max.KF: 0.5840118192140942
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
