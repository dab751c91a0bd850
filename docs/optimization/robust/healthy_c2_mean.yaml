# CMA-ES distribution mean after generation 92
# made by: exo-gait optimize-reflex --condition healthy --init runs/reflex/robust/c1_mean_g41.yaml --judge nominal --aggregate q75 --popsize 12 --variants 6 --init-noise 0.02 --resample --rel-std 0.03 --delay-jitter 0.002 --push 6 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=1000 --weight speed=1000 --weight fall=1000 --weight strike_sink=400 --weight strike_knee=4 --generations 300 --seed 38 --out runs/reflex/robust/c2.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/robust/c1_mean_g41.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.05021775082856889
      hip_flexion_r.offset: -0.028343969187156183
      knee_angle_r.offset: 0.06000658775555007
      ankle_angle_r.offset: 0.0104188726181964
      hip_flexion_l.offset: 0.0553250094227866
      knee_angle_l.offset: 0.22833814461760893
      ankle_angle_l.offset: 0.09992855595423322
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 1.0798657018711417
      S11111.tib_ant.L0: 0.47699878305107146
      S11111.tib_ant-soleus.KF: 0.13423437972595598
      S00111.soleus.KF: 2.094805914023158
      S00111.gastroc.KF: 4.878774420124279
      S00011.vasti.KF: 0.2536802486197854
      S00011.vasti.C0: 0.43544540083637884
      S00011.vasti-knee_angle.pos_max: -0.34573256507231326
      S00011.hamstrings-pelvis_tilt.KP: 1.8704326252743588
      S00011.hamstrings-pelvis_tilt.KV: 0.0728360708469319
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.029474688438196388
      S00011.glut_max-pelvis_tilt.KP: 2.997600021441726
      S00011.glut_max-pelvis_tilt.KV: 0.2484648224770157
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.05569920489123635
      S00011.iliopsoas-pelvis_tilt.KP: -5.339646898061658
      S00011.iliopsoas-pelvis_tilt.KV: -1.5469896948510633
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.058187763631032806
      S00100.iliopsoas.C0: 0.7227871724108091
      S00100.glut_max.C0: -0.13972168891336428
      S11000.iliopsoas.KL: 0.8292384981779914
      S11000.iliopsoas.L0: 2.0
      S11000.iliopsoas-pelvis_tilt.KP: 0.2185129595328184
      S11000.iliopsoas-pelvis_tilt.KV: 0.22878864103311256
      S11000.iliopsoas-pelvis_tilt.P0: -0.06745120384918504
      S11000.iliopsoas-hamstrings.KL: -0.18328973416342928
      S11000.iliopsoas-hamstrings.L0: 1.4863192746152902
      S11000.hamstrings.KF: 0.17638357656555553
      S11000.glut_max.KF: 1.1245997809541493
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
