# exo_gait reflex parameters for condition 'weak_hamstring', CMA-ES generation 48, score 3.1828
# {"fall": 0.0, "speed": 0.0, "effort": 1.1885, "grf": 0.5, "knee_limit": 1.3118, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "total": 3.0003, "fell": 0.0, "proximity": 0.1825}
# made by: exo-gait optimize-reflex --condition weak_hamstring --objective patient --init params/reflex/thesis/stageB1_g61.yaml --proximity 1 --popsize 16 --variants 1 --rel-std 0.1 --generations 60 --duration 10 --seed 3 --nthread 1 --out params/reflex/thesis/own/weak_hamstring.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageB1_g61.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07414528464221777
      hip_flexion_r.offset: 0.06296421704760635
      knee_angle_r.offset: 0.07814931825382354
      ankle_angle_r.offset: 0.09766846870246457
      hip_flexion_l.offset: -0.05622547449824988
      knee_angle_l.offset: 0.12700357108736565
      ankle_angle_l.offset: 0.005838188912182789
      stance_load_threshold: 0.13153929987230853
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.3245213670603466
      S11111.tib_ant.L0: 0.5529717796616509
      S11111.tib_ant-soleus.KF: -0.8626780228952753
      S00111.soleus.KF: 0.19323072629573168
      S00111.gastroc.KF: 1.63558859228276
      S00011.vasti.KF: 1.9542923333822537
      S00011.vasti.C0: 0.08095144796129947
      S00011.vasti-knee_angle.pos_max: -0.11282380203710768
      S00011.hamstrings-pelvis_tilt.KP: 2.017424221274966
      S00011.hamstrings-pelvis_tilt.KV: 0.5718234536260172
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.11359991383327687
      S00011.glut_max-pelvis_tilt.KP: 3.7086185736760395
      S00011.glut_max-pelvis_tilt.KV: 1.1232066774838807
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.02531260957269754
      S00011.iliopsoas-pelvis_tilt.KP: -2.0814432430078056
      S00011.iliopsoas-pelvis_tilt.KV: -0.48510622750455
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.24875883293012316
      S00100.iliopsoas.C0: 0.5898008234572751
      S00100.glut_max.C0: 0.04359981457960378
      S11000.iliopsoas.KL: 0.4093185233091763
      S11000.iliopsoas.L0: 0.5698494430466929
      S11000.iliopsoas-pelvis_tilt.KP: 0.7347388193812846
      S11000.iliopsoas-pelvis_tilt.KV: 0.12947126295374808
      S11000.iliopsoas-pelvis_tilt.P0: 0.006028454619894659
      S11000.iliopsoas-hamstrings.KL: -1.3161632176819422
      S11000.iliopsoas-hamstrings.L0: 0.7441974754339105
      S11000.hamstrings.KF: 0.15935230411568116
      S11000.glut_max.KF: 0.44676127245842406
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
