# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 4, score 150.3882
# {"fall": 0.0, "speed": 22.4094, "effort": 1.821, "grf": 50.3049, "knee_limit": 0.4301, "asymmetry": 0.0, "ranges": 1.334, "stance": 56.073, "strike": 18.0159, "total": 150.3882, "fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_c3_mean.yaml --judge nominal --aggregate mean --popsize 12 --variants 10 --init-noise 0.03 --resample --rel-std 0.03 --delay-jitter 0.002 --push 10 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=2000 --weight speed=1000 --weight fall=3000 --weight strike_sink=400 --weight strike_knee=4 --generations 400 --seed 40 --out runs/reflex/robust/c4.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from docs/optimization/robust/healthy_c3_mean.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.0014060661469620893
      hip_flexion_r.offset: -0.08570409081849471
      knee_angle_r.offset: 0.13769158463972803
      ankle_angle_r.offset: -0.0005722622405502278
      hip_flexion_l.offset: 0.03498355989915272
      knee_angle_l.offset: 0.19344487181529504
      ankle_angle_l.offset: 0.08512166420355793
      stance_load_threshold: 0.004168239022253599
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.9394702263393868
      S11111.tib_ant.L0: 0.5199425177547828
      S11111.tib_ant-soleus.KF: 0.11611279748293928
      S00111.soleus.KF: 2.022946568333762
      S00111.gastroc.KF: 4.908039565877945
      S00011.vasti.KF: 0.24897049336264143
      S00011.vasti.C0: 0.46252075464905107
      S00011.vasti-knee_angle.pos_max: -0.3640773781187357
      S00011.hamstrings-pelvis_tilt.KP: 2.425318183231787
      S00011.hamstrings-pelvis_tilt.KV: 0.07926453726377247
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.022974720810090492
      S00011.glut_max-pelvis_tilt.KP: 1.95356302170462
      S00011.glut_max-pelvis_tilt.KV: 0.09484736615405932
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.03419909482746356
      S00011.iliopsoas-pelvis_tilt.KP: -5.568181878565955
      S00011.iliopsoas-pelvis_tilt.KV: -1.4430038691982265
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.15544150513958896
      S00100.iliopsoas.C0: 0.932505094750135
      S00100.glut_max.C0: -0.028126230321911885
      S11000.iliopsoas.KL: 0.7625767450245727
      S11000.iliopsoas.L0: 1.5495697137749855
      S11000.iliopsoas-pelvis_tilt.KP: 0.24551611714745974
      S11000.iliopsoas-pelvis_tilt.KV: 0.18776779182735268
      S11000.iliopsoas-pelvis_tilt.P0: -0.027172011512455498
      S11000.iliopsoas-hamstrings.KL: -0.11736728261374853
      S11000.iliopsoas-hamstrings.L0: 1.9480566232251553
      S11000.hamstrings.KF: 0.07679082129753911
      S11000.glut_max.KF: 1.3287807145778776
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
