# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 96, score 8.6807
# {"fall": 0.0, "speed": 0.0, "effort": 1.4813, "grf": 5.3758, "knee_limit": 0.4267, "asymmetry": 0.0, "ranges": 0.5442, "stance": 0.8527, "total": 8.6807}
# made by: exo-gait optimize-reflex --condition healthy --init runs/reflex/healthy_stage2.yaml --generations 400 --popsize 32 --seed 3 --duration 15 --rel-std 0.15 --out runs/reflex/healthy3.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/healthy_stage2.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.04302252343903437
      hip_flexion_r.offset: 0.012020607411683367
      knee_angle_r.offset: 0.10288525701912095
      ankle_angle_r.offset: 0.10487130261213067
      hip_flexion_l.offset: 0.04433563132283578
      knee_angle_l.offset: 0.05139315424800327
      ankle_angle_l.offset: 0.04578294650441822
      stance_load_threshold: 0.05300097184801511
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.8424509029701466
      S11111.tib_ant.L0: 0.5517239128974002
      S11111.tib_ant-soleus.KF: 0.059948541527743794
      S00111.soleus.KF: 2.034222109939334
      S00111.gastroc.KF: 4.437942779931679
      S00011.vasti.KF: 0.5362018666780974
      S00011.vasti.C0: 0.31566628457664175
      S00011.vasti-knee_angle.pos_max: -0.3324048229561576
      S00011.hamstrings-pelvis_tilt.KP: 0.9749180465767953
      S00011.hamstrings-pelvis_tilt.KV: 0.2675002073363385
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.06971787648206675
      S00011.glut_max-pelvis_tilt.KP: 2.6537962730173943
      S00011.glut_max-pelvis_tilt.KV: 0.3235763598554879
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.005219472647938749
      S00011.iliopsoas-pelvis_tilt.KP: -4.066270193878865
      S00011.iliopsoas-pelvis_tilt.KV: -1.033686412743428
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.12104291449030236
      S00100.iliopsoas.C0: 0.7240030538550554
      S00100.glut_max.C0: -0.19431219483394263
      S11000.iliopsoas.KL: 0.5662901889088252
      S11000.iliopsoas.L0: 1.3766895061998157
      S11000.iliopsoas-pelvis_tilt.KP: 0.9268517425393701
      S11000.iliopsoas-pelvis_tilt.KV: 0.1645917580010367
      S11000.iliopsoas-pelvis_tilt.P0: -0.06210433681720594
      S11000.iliopsoas-hamstrings.KL: -0.150563446191312
      S11000.iliopsoas-hamstrings.L0: 0.7446562000325304
      S11000.hamstrings.KF: 0.07012214293063962
      S11000.glut_max.KF: 1.0987792894843265
