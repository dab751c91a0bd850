# exo_gait reflex parameters for condition 'short_hamstring', CMA-ES generation 39, score 4.8996
# {"fall": 0.0, "speed": 0.0, "effort": 1.4977, "grf": 3.0751, "knee_limit": 0.2296, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "stride": 0.0, "total": 4.8023, "fell": 0.0, "proximity": 0.0973}
# made by: exo-gait optimize-reflex --condition short_hamstring --objective patient --init params/reflex/thesis.yaml --proximity 1 --variants 4 --resample --popsize 12 --rel-std 0.02 --generations 40 --duration 10 --seed 1 --nthread 2 --out params/reflex/thesis/own/short_hamstring.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08332592059113159
      hip_flexion_r.offset: -0.01126506641701663
      knee_angle_r.offset: -0.011652106404849025
      ankle_angle_r.offset: 0.13322125740459795
      hip_flexion_l.offset: -0.10455234741522425
      knee_angle_l.offset: -0.009490164916834033
      ankle_angle_l.offset: -0.06890696499542769
      stance_load_threshold: 0.17422968575397227
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.5356482794737146
      S11111.tib_ant.L0: 0.5756234810392238
      S11111.tib_ant-soleus.KF: -0.6288943766070031
      S00111.soleus.KF: 1.2855105522676373
      S00111.gastroc.KF: 1.2918230463077132
      S00011.vasti.KF: 1.9966865035327903
      S00011.vasti.C0: 0.24592265054705514
      S00011.vasti-knee_angle.pos_max: -0.2552206694154486
      S00011.hamstrings-pelvis_tilt.KP: 2.231207697036405
      S00011.hamstrings-pelvis_tilt.KV: 0.7298462150633254
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: 0.02262212567967476
      S00011.glut_max-pelvis_tilt.KP: 4.807238530087489
      S00011.glut_max-pelvis_tilt.KV: 0.7605582009507202
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.012781340394090854
      S00011.iliopsoas-pelvis_tilt.KP: -2.7822541915348853
      S00011.iliopsoas-pelvis_tilt.KV: -0.39705646013325063
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2667941208064753
      S00100.iliopsoas.C0: 0.8390185587690314
      S00100.glut_max.C0: -0.0601873097805854
      S11000.iliopsoas.KL: 0.7580570453158961
      S11000.iliopsoas.L0: 0.5726712038776791
      S11000.iliopsoas-pelvis_tilt.KP: 0.8714315308830871
      S11000.iliopsoas-pelvis_tilt.KV: 0.14566896677608662
      S11000.iliopsoas-pelvis_tilt.P0: 0.021997364525707497
      S11000.iliopsoas-hamstrings.KL: -0.5193432647721758
      S11000.iliopsoas-hamstrings.L0: 1.00839964951936
      S11000.hamstrings.KF: 0.09730574326891521
      S11000.glut_max.KF: 0.5866447504959891
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
