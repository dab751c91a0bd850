# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 110, score 26.4015
# {"fall": 0.0, "speed": 0.0, "effort": 1.1009, "grf": 1.1567, "knee_limit": 1.1575, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "total": 26.4015, "fell": 0.0, "short_hamstring": 6.904, "short_hamstring.fell": 0.0, "weak_iliopsoas": 3.489, "weak_iliopsoas.fell": 0.0, "hamstrings.fmax=0.6": 4.442, "hamstrings.fmax=0.6.fell": 0.0, "weak_hamstring": 8.1515, "weak_hamstring.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective patient --model short_hamstring --model weak_iliopsoas --model hamstrings.fmax=0.6 --model weak_hamstring --init params/reflex/thesis/stageA.yaml --popsize 24 --variants 1 --rel-std 0.1 --generations 300 --duration 10 --seed 5 --nthread 2 --out params/reflex/thesis/stageB1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageA.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.10163780295798289
      hip_flexion_r.offset: -0.004485216338055677
      knee_angle_r.offset: 0.03465132321934948
      ankle_angle_r.offset: 0.12747344842200362
      hip_flexion_l.offset: -0.15344833878728886
      knee_angle_l.offset: 0.04156459323253852
      ankle_angle_l.offset: -0.011869642367444817
      stance_load_threshold: 0.15454012245486265
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.44619032445566875
      S11111.tib_ant.L0: 0.6129084057986972
      S11111.tib_ant-soleus.KF: -0.7666157455017732
      S00111.soleus.KF: 1.0293089378245315
      S00111.gastroc.KF: 1.6829533746309748
      S00011.vasti.KF: 2.4640211035626494
      S00011.vasti.C0: 0.22349647580948812
      S00011.vasti-knee_angle.pos_max: -0.3029883308373199
      S00011.hamstrings-pelvis_tilt.KP: 2.34812730104572
      S00011.hamstrings-pelvis_tilt.KV: 0.6037020316134343
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.031240136879373066
      S00011.glut_max-pelvis_tilt.KP: 3.328859247476164
      S00011.glut_max-pelvis_tilt.KV: 0.59613523818391
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.01006976079413615
      S00011.iliopsoas-pelvis_tilt.KP: -2.620970334269908
      S00011.iliopsoas-pelvis_tilt.KV: -0.3879772514005899
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.23288777647536432
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.019668347848438097
      S11000.iliopsoas.KL: 0.598258349339162
      S11000.iliopsoas.L0: 0.7367060616871309
      S11000.iliopsoas-pelvis_tilt.KP: 0.8281555684202596
      S11000.iliopsoas-pelvis_tilt.KV: 0.12566917750341017
      S11000.iliopsoas-pelvis_tilt.P0: 0.042230227999423275
      S11000.iliopsoas-hamstrings.KL: -0.5026155488522146
      S11000.iliopsoas-hamstrings.L0: 0.9664422877504696
      S11000.hamstrings.KF: 0.13303598277713072
      S11000.glut_max.KF: 0.39299588724938084
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
