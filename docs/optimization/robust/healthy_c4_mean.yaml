# CMA-ES distribution mean after generation 326
# made by: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_c3_mean.yaml --judge nominal --aggregate mean --popsize 12 --variants 10 --init-noise 0.03 --resample --rel-std 0.03 --delay-jitter 0.002 --push 10 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=2000 --weight speed=1000 --weight fall=3000 --weight strike_sink=400 --weight strike_knee=4 --generations 400 --seed 40 --out runs/reflex/robust/c4.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from docs/optimization/robust/healthy_c3_mean.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.02224612254689418
      hip_flexion_r.offset: -0.11403506243421475
      knee_angle_r.offset: 0.18926768602251187
      ankle_angle_r.offset: 0.029521024584476564
      hip_flexion_l.offset: 0.09474124861875802
      knee_angle_l.offset: 0.18705219403090143
      ankle_angle_l.offset: 0.06256306819341502
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.8310848043164176
      S11111.tib_ant.L0: 0.5304771529080936
      S11111.tib_ant-soleus.KF: 0.13502732187059308
      S00111.soleus.KF: 2.0250905524111045
      S00111.gastroc.KF: 6.069176230089859
      S00011.vasti.KF: 0.2556753581468526
      S00011.vasti.C0: 0.44717830152816723
      S00011.vasti-knee_angle.pos_max: -0.338128532786479
      S00011.hamstrings-pelvis_tilt.KP: 2.104504277806396
      S00011.hamstrings-pelvis_tilt.KV: 0.05952994501846459
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: 0.03947962613801738
      S00011.glut_max-pelvis_tilt.KP: 1.9856675682220122
      S00011.glut_max-pelvis_tilt.KV: 0.11278857531495362
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.03802366915641855
      S00011.iliopsoas-pelvis_tilt.KP: -4.090049059395637
      S00011.iliopsoas-pelvis_tilt.KV: -1.715772131841962
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.10978312888473019
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.010305497959994027
      S11000.iliopsoas.KL: 0.8170709515589077
      S11000.iliopsoas.L0: 1.5398935753852347
      S11000.iliopsoas-pelvis_tilt.KP: 0.2999534151332401
      S11000.iliopsoas-pelvis_tilt.KV: 0.14134104893077115
      S11000.iliopsoas-pelvis_tilt.P0: -0.053980140986700884
      S11000.iliopsoas-hamstrings.KL: -0.177743063703882
      S11000.iliopsoas-hamstrings.L0: 2.0
      S11000.hamstrings.KF: 0.12393945293985692
      S11000.glut_max.KF: 1.2584567029410354
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
