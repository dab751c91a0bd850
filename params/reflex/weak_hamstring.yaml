# exo_gait reflex parameters for condition 'weak_hamstring', CMA-ES generation 18, score 3.9697
# {"fall": 0.0, "speed": 0.0, "effort": 2.6691, "grf": 0.7194, "knee_limit": 0.5813, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "total": 3.9697}
# made by: exo-gait optimize-reflex --condition weak_hamstring --objective patient --init runs/reflex/patients/weak_hamstring.search.yaml --generations 20 --popsize 16 --seed 2 --duration 20 --variants 2 --rel-std 0.05 --nthread 1 --out runs/reflex/patients/weak_hamstring.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/patients/weak_hamstring.search.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: 0.029355060784876996
      hip_flexion_r.offset: 0.008632348185632027
      knee_angle_r.offset: 0.041378513851751134
      ankle_angle_r.offset: 0.027630347968987674
      hip_flexion_l.offset: 0.15050295307338904
      knee_angle_l.offset: 0.07338458114909918
      ankle_angle_l.offset: 0.006311317048472733
      stance_load_threshold: 0.07627078529276117
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.7737556603014532
      S11111.tib_ant.L0: 0.0
      S11111.tib_ant-soleus.KF: 0.09868338382473796
      S00111.soleus.KF: 1.6149569293787982
      S00111.gastroc.KF: 2.8309314010582076
      S00011.vasti.KF: 0.40175467219834515
      S00011.vasti.C0: 0.4396941830314469
      S00011.vasti-knee_angle.pos_max: -0.575303792468421
      S00011.hamstrings-pelvis_tilt.KP: 3.9018590451239614
      S00011.hamstrings-pelvis_tilt.KV: 0.05288539438343646
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.06174879924761879
      S00011.glut_max-pelvis_tilt.KP: 6.325099507447013
      S00011.glut_max-pelvis_tilt.KV: 0.7216846135068888
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.009251641600572985
      S00011.iliopsoas-pelvis_tilt.KP: -3.3268900251978195
      S00011.iliopsoas-pelvis_tilt.KV: -1.8424507097336722
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: -0.14087225779835286
      S00100.iliopsoas.C0: 0.852861386765497
      S00100.glut_max.C0: -0.07039896158317777
      S11000.iliopsoas.KL: 0.3410512812787854
      S11000.iliopsoas.L0: 1.3775879383756011
      S11000.iliopsoas-pelvis_tilt.KP: -0.27734273810784243
      S11000.iliopsoas-pelvis_tilt.KV: 0.07954202864514205
      S11000.iliopsoas-pelvis_tilt.P0: -0.06984938758371187
      S11000.iliopsoas-hamstrings.KL: -0.11934022045393806
      S11000.iliopsoas-hamstrings.L0: 2.0
      S11000.hamstrings.KF: -0.061387209276102236
      S11000.glut_max.KF: 0.6091704133522393
