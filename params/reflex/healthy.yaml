# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 16, score 23.2130
# {"fall": 0.0, "speed": 7.7416, "effort": 1.345, "grf": 8.6029, "knee_limit": 0.0679, "asymmetry": 3.6209, "ranges": 0.2654, "stance": 1.5693, "total": 23.213}
# made by: exo-gait optimize-reflex --condition healthy --init params/reflex/gh2010_scone_hyfydy.yaml --generations 300 --popsize 32 --seed 1 --out runs/reflex/healthy.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/gh2010_scone_hyfydy.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: 8.34560680756137e-05
      hip_flexion_r.offset: 0.03509547626115716
      knee_angle_r.offset: 0.07015799723050706
      ankle_angle_r.offset: -0.007193312387086278
      hip_flexion_l.offset: -0.05341813800035327
      knee_angle_l.offset: 0.03536838112513036
      ankle_angle_l.offset: 0.04285964518549876
      stance_load_threshold: 0.08980338749496186
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 1.218910875948012
      S11111.tib_ant.L0: 0.6577614563833661
      S11111.tib_ant-soleus.KF: 0.05126133050345167
      S00111.soleus.KF: 1.9367559195335544
      S00111.gastroc.KF: 3.103188424640674
      S00011.vasti.KF: 1.2772764104611138
      S00011.vasti.C0: 0.22798991927860465
      S00011.vasti-knee_angle.pos_max: -0.34204198288485227
      S00011.hamstrings-pelvis_tilt.KP: 1.0480743692308694
      S00011.hamstrings-pelvis_tilt.KV: 0.23073548977786176
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.0018862488013468258
      S00011.glut_max-pelvis_tilt.KP: 1.37588867174985
      S00011.glut_max-pelvis_tilt.KV: 0.22491602848656597
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.02576375901831783
      S00011.iliopsoas-pelvis_tilt.KP: -2.728516483683692
      S00011.iliopsoas-pelvis_tilt.KV: -0.6809621810573063
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.11993169780438998
      S00100.iliopsoas.C0: 0.41444221609203025
      S00100.glut_max.C0: -0.158203920518791
      S11000.iliopsoas.KL: 0.8070782565308993
      S11000.iliopsoas.L0: 1.068087676026753
      S11000.iliopsoas-pelvis_tilt.KP: 0.8067589551386414
      S11000.iliopsoas-pelvis_tilt.KV: 0.14064323474722434
      S11000.iliopsoas-pelvis_tilt.P0: -0.046405371516685834
      S11000.iliopsoas-hamstrings.KL: -0.16514051802918167
      S11000.iliopsoas-hamstrings.L0: 0.7870986375565406
      S11000.hamstrings.KF: 0.15847807210291204
      S11000.glut_max.KF: 0.7358938093537805
