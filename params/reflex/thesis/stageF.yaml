# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 7, score 90.3116
# {"fall": 0.0, "speed": 16.8541, "effort": 1.3143, "grf": 12.6113, "knee_limit": 1.2034, "asymmetry": 0.0, "ranges": 10.7148, "stance": 0.0, "strike": 0.0, "total": 90.3116, "fell": 0.0, "perturbed": 28.6257, "perturbed.fell": 0.0, "short_hamstring": 6.1297, "short_hamstring.fell": 0.0, "weak_hamstring": 8.7597, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 4.0986, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 9 --nthread 2 --out params/reflex/thesis/stageF.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.09071838923894937
      hip_flexion_r.offset: 0.013088487835340536
      knee_angle_r.offset: 0.02044035921286972
      ankle_angle_r.offset: 0.1074110451028599
      hip_flexion_l.offset: -0.12160378235600493
      knee_angle_l.offset: 0.007754259084900852
      ankle_angle_l.offset: 0.028121924828019406
      stance_load_threshold: 0.14193514195610293
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4570914262790012
      S11111.tib_ant.L0: 0.5844856727601414
      S11111.tib_ant-soleus.KF: -0.7239589160897782
      S00111.soleus.KF: 1.118755686867661
      S00111.gastroc.KF: 1.5984623064720151
      S00011.vasti.KF: 2.4141525137000146
      S00011.vasti.C0: 0.2344805376468689
      S00011.vasti-knee_angle.pos_max: -0.2767551386151292
      S00011.hamstrings-pelvis_tilt.KP: 2.126918435103096
      S00011.hamstrings-pelvis_tilt.KV: 0.7800774491654735
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.01452079612378303
      S00011.glut_max-pelvis_tilt.KP: 4.3033454623035405
      S00011.glut_max-pelvis_tilt.KV: 0.6736477002178775
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.014226999550490865
      S00011.iliopsoas-pelvis_tilt.KP: -2.817967789668544
      S00011.iliopsoas-pelvis_tilt.KV: -0.4202649502794044
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2850856888557144
      S00100.iliopsoas.C0: 0.7509318578346423
      S00100.glut_max.C0: -0.03614579753603475
      S11000.iliopsoas.KL: 0.7517983507183728
      S11000.iliopsoas.L0: 0.7764071367938823
      S11000.iliopsoas-pelvis_tilt.KP: 0.696106612676884
      S11000.iliopsoas-pelvis_tilt.KV: 0.12075144227096918
      S11000.iliopsoas-pelvis_tilt.P0: 0.028265189904893427
      S11000.iliopsoas-hamstrings.KL: -0.5468503364184265
      S11000.iliopsoas-hamstrings.L0: 1.1882140634438303
      S11000.hamstrings.KF: 0.12152770659555882
      S11000.glut_max.KF: 0.5064236506850431
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
