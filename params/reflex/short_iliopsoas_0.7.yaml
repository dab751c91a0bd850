# exo_gait reflex parameters for condition 'short_iliopsoas_0.7', CMA-ES generation 12, score 2.4308
# {"fall": 0.0, "speed": 0.0, "effort": 1.7327, "grf": 0.2926, "knee_limit": 0.4056, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "total": 2.4308}
# made by: exo-gait optimize-reflex --condition short_iliopsoas_0.7 --objective patient --init runs/reflex/patients/short_iliopsoas_0.7.yaml --generations 30 --popsize 16 --seed 3 --duration 20 --variants 3 --rel-std 0.05 --nthread 1 --out runs/reflex/patients/short_iliopsoas_0.7.robust.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/patients/short_iliopsoas_0.7.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.10746993955440845
      hip_flexion_r.offset: 0.048706054332438665
      knee_angle_r.offset: -0.011938957607605757
      ankle_angle_r.offset: 0.03742522159934357
      hip_flexion_l.offset: 0.056945897504769194
      knee_angle_l.offset: 0.06585104352475461
      ankle_angle_l.offset: 0.07818017015582504
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 1.1161813766296853
      S11111.tib_ant.L0: 0.6319026524783591
      S11111.tib_ant-soleus.KF: 0.10711503163953802
      S00111.soleus.KF: 0.09957519309719853
      S00111.gastroc.KF: 6.925840549773007
      S00011.vasti.KF: 0.27528921412308466
      S00011.vasti.C0: 0.3460915173269647
      S00011.vasti-knee_angle.pos_max: -0.3877438274666133
      S00011.hamstrings-pelvis_tilt.KP: 1.9418782804448635
      S00011.hamstrings-pelvis_tilt.KV: 0.0433458664844397
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.041413956591830545
      S00011.glut_max-pelvis_tilt.KP: 3.749277635180771
      S00011.glut_max-pelvis_tilt.KV: 0.18467376526998655
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.026072719893652802
      S00011.iliopsoas-pelvis_tilt.KP: -3.5639217222586743
      S00011.iliopsoas-pelvis_tilt.KV: -1.3704599069127144
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.13577675792272972
      S00100.iliopsoas.C0: 0.40614861935267205
      S00100.glut_max.C0: -0.2218943640707564
      S11000.iliopsoas.KL: 0.381491386519095
      S11000.iliopsoas.L0: 1.796655024269993
      S11000.iliopsoas-pelvis_tilt.KP: 0.1874076455333438
      S11000.iliopsoas-pelvis_tilt.KV: 0.1997893976517679
      S11000.iliopsoas-pelvis_tilt.P0: -0.0305915921881087
      S11000.iliopsoas-hamstrings.KL: -0.15162681247224324
      S11000.iliopsoas-hamstrings.L0: 1.9317200293929937
      S11000.hamstrings.KF: 0.10808961047287133
      S11000.glut_max.KF: 1.156975256366252
