# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 134, score 102.3423
# {"fall": 0.0, "speed": 0.0, "effort": 1.2228, "grf": 4.1216, "knee_limit": 0.8411, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "total": 102.3423, "fell": 0.0, "short_hamstring": 6.9391, "short_hamstring.fell": 0.0, "weak_hamstring": 84.6543, "weak_hamstring.fell": 1.0, "weak_iliopsoas": 4.5634, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective patient --model short_hamstring --model weak_hamstring --model weak_iliopsoas --model-weight 1 --init params/reflex/healthy.yaml --popsize 24 --variants 1 --rel-std 0.1 --generations 400 --duration 10 --seed 2 --nthread 2 --out params/reflex/thesis/stageA.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/healthy.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.036268284261977264
      hip_flexion_r.offset: -0.01586474384219593
      knee_angle_r.offset: 0.007757416277644701
      ankle_angle_r.offset: 0.12049576960784578
      hip_flexion_l.offset: -0.08270637916946584
      knee_angle_l.offset: 0.04101692428809336
      ankle_angle_l.offset: 0.022901631810578152
      stance_load_threshold: 0.08783600966627324
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.2944237523267432
      S11111.tib_ant.L0: 0.40155788125060454
      S11111.tib_ant-soleus.KF: -0.4363228094364187
      S00111.soleus.KF: 1.223854309427707
      S00111.gastroc.KF: 1.5881778817470065
      S00011.vasti.KF: 1.8843006352040046
      S00011.vasti.C0: 0.19086682821584078
      S00011.vasti-knee_angle.pos_max: -0.22902815347711425
      S00011.hamstrings-pelvis_tilt.KP: 1.6354514312169597
      S00011.hamstrings-pelvis_tilt.KV: 0.46809808068938147
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.044391953334747276
      S00011.glut_max-pelvis_tilt.KP: 1.8869134906266556
      S00011.glut_max-pelvis_tilt.KV: 0.632894190679137
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.024876767146930386
      S00011.iliopsoas-pelvis_tilt.KP: -1.636567133012193
      S00011.iliopsoas-pelvis_tilt.KV: -0.6966130868974849
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.10851005390111862
      S00100.iliopsoas.C0: 0.7961032939982013
      S00100.glut_max.C0: -0.007173944991747103
      S11000.iliopsoas.KL: 0.34902704236363924
      S11000.iliopsoas.L0: 0.611667947030414
      S11000.iliopsoas-pelvis_tilt.KP: 1.5372564369913837
      S11000.iliopsoas-pelvis_tilt.KV: 0.0203935645010955
      S11000.iliopsoas-pelvis_tilt.P0: 0.05896948219789126
      S11000.iliopsoas-hamstrings.KL: -0.5885553269336888
      S11000.iliopsoas-hamstrings.L0: 0.6903224034834324
      S11000.hamstrings.KF: 0.16120059083024554
      S11000.glut_max.KF: 0.2548107114106868
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
