# exo_gait reflex parameters for condition 'short_hamstring_0.9', CMA-ES generation 15, score 2.1071
# {"fall": 0.0, "speed": 0.0, "effort": 1.426, "grf": 0.2541, "knee_limit": 0.427, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "total": 2.1071}
# made by: exo-gait optimize-reflex --condition short_hamstring_0.9 --objective patient --init runs/reflex/patients/short_hamstring_0.9.search.yaml --generations 20 --popsize 16 --seed 2 --duration 20 --variants 2 --rel-std 0.05 --nthread 1 --out runs/reflex/patients/short_hamstring_0.9.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/patients/short_hamstring_0.9.search.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.05061140394066169
      hip_flexion_r.offset: -0.013650413058113934
      knee_angle_r.offset: -0.004405525657564371
      ankle_angle_r.offset: 0.031097874278544393
      hip_flexion_l.offset: 0.03856626104175273
      knee_angle_l.offset: 0.1409517259837257
      ankle_angle_l.offset: 0.1565911856939235
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 1.6021205773808007
      S11111.tib_ant.L0: 0.7299238664210295
      S11111.tib_ant-soleus.KF: 0.1173851125872731
      S00111.soleus.KF: 1.9821467458201993
      S00111.gastroc.KF: 9.740937105553037
      S00011.vasti.KF: 0.41678166135770395
      S00011.vasti.C0: 0.32497397364066055
      S00011.vasti-knee_angle.pos_max: -0.5401694279409086
      S00011.hamstrings-pelvis_tilt.KP: 3.507293214724479
      S00011.hamstrings-pelvis_tilt.KV: 0.17171967283903275
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.000839271271258317
      S00011.glut_max-pelvis_tilt.KP: 0.6474640715437324
      S00011.glut_max-pelvis_tilt.KV: 0.21388092336129633
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.006210304636197313
      S00011.iliopsoas-pelvis_tilt.KP: -6.731252259513485
      S00011.iliopsoas-pelvis_tilt.KV: -0.3210106833689046
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.10556155839593379
      S00100.iliopsoas.C0: 0.639150395042003
      S00100.glut_max.C0: -0.13328929124360844
      S11000.iliopsoas.KL: 1.032375233675512
      S11000.iliopsoas.L0: 1.4185100268220867
      S11000.iliopsoas-pelvis_tilt.KP: 0.1201569453215702
      S11000.iliopsoas-pelvis_tilt.KV: 0.09607085553038211
      S11000.iliopsoas-pelvis_tilt.P0: -0.015042024138062554
      S11000.iliopsoas-hamstrings.KL: -0.11748203111446719
      S11000.iliopsoas-hamstrings.L0: 1.5709540948401672
      S11000.hamstrings.KF: 0.23364118328797542
      S11000.glut_max.KF: 1.4221681105689414
