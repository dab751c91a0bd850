# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 186, score 101.4000
# {"fall": 0.0, "speed": 0.0646, "effort": 1.8558, "grf": 47.6275, "knee_limit": 0.4323, "asymmetry": 0.0, "ranges": 1.8347, "stance": 27.4942, "strike": 22.0908, "total": 101.4, "fell": 1.0}
# made by: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_c2_mean.yaml --judge nominal --aggregate q75 --popsize 12 --variants 6 --init-noise 0.03 --resample --rel-std 0.03 --delay-jitter 0.002 --push 10 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=1000 --weight speed=1000 --weight fall=1000 --weight strike_sink=400 --weight strike_knee=4 --generations 300 --seed 39 --out runs/reflex/robust/c3.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from docs/optimization/robust/healthy_c2_mean.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.016911519506371403
      hip_flexion_r.offset: -0.062287091601393896
      knee_angle_r.offset: 0.09051120379113343
      ankle_angle_r.offset: 0.03245457280004085
      hip_flexion_l.offset: 0.05960914635837036
      knee_angle_l.offset: 0.18541251777145235
      ankle_angle_l.offset: 0.07447078211079003
      stance_load_threshold: 0.030260332526099495
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.9191711764744366
      S11111.tib_ant.L0: 0.4829225008451461
      S11111.tib_ant-soleus.KF: 0.10514538691950867
      S00111.soleus.KF: 2.037921982147525
      S00111.gastroc.KF: 4.553163322545098
      S00011.vasti.KF: 0.1871935795227543
      S00011.vasti.C0: 0.4697085463373376
      S00011.vasti-knee_angle.pos_max: -0.36055955820001356
      S00011.hamstrings-pelvis_tilt.KP: 2.352467541996137
      S00011.hamstrings-pelvis_tilt.KV: 0.08411203459734233
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.03755398099543
      S00011.glut_max-pelvis_tilt.KP: 2.1691505398759325
      S00011.glut_max-pelvis_tilt.KV: 0.12803017014078177
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.028007814101648133
      S00011.iliopsoas-pelvis_tilt.KP: -5.377886153839537
      S00011.iliopsoas-pelvis_tilt.KV: -1.4626073058633038
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.140824678618194
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.029419838505039736
      S11000.iliopsoas.KL: 0.7766450825732218
      S11000.iliopsoas.L0: 1.6412451775953503
      S11000.iliopsoas-pelvis_tilt.KP: 0.26150120775867264
      S11000.iliopsoas-pelvis_tilt.KV: 0.18607077055934487
      S11000.iliopsoas-pelvis_tilt.P0: -0.01754835953352
      S11000.iliopsoas-hamstrings.KL: -0.12251915869640177
      S11000.iliopsoas-hamstrings.L0: 2.0
      S11000.hamstrings.KF: 0.07878833855705465
      S11000.glut_max.KF: 1.2765566014455652
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
