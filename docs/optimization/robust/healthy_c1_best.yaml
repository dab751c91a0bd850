# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 96, score 59.8071
# {"fall": 0.0, "speed": 1.2508, "effort": 1.6966, "grf": 21.8144, "knee_limit": 0.4432, "asymmetry": 0.0, "ranges": 1.2058, "stance": 22.6019, "strike": 10.7945, "total": 59.8071, "fell": 1.0}
# made by: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_stage8.yaml --judge nominal --aggregate q75 --popsize 12 --variants 6 --init-noise 0.01 --resample --rel-std 0.03 --delay-jitter 0.001 --push 3 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=1000 --weight speed=1000 --weight fall=1000 --weight strike_sink=400 --weight strike_knee=4 --generations 300 --seed 37 --out runs/reflex/robust/c1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from docs/optimization/robust/healthy_stage8.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.083951614431289
      hip_flexion_r.offset: 0.030272493974641372
      knee_angle_r.offset: 0.034399095160798115
      ankle_angle_r.offset: 0.04899127402565641
      hip_flexion_l.offset: 0.11421890116241562
      knee_angle_l.offset: 0.062182623430744766
      ankle_angle_l.offset: 0.12856046339547775
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 1.0697285601267184
      S11111.tib_ant.L0: 0.5293227230444365
      S11111.tib_ant-soleus.KF: 0.11579428185676727
      S00111.soleus.KF: 2.2699352029298234
      S00111.gastroc.KF: 5.899290399579511
      S00011.vasti.KF: 0.26508512993005595
      S00011.vasti.C0: 0.39083656631936126
      S00011.vasti-knee_angle.pos_max: -0.36199767033414587
      S00011.hamstrings-pelvis_tilt.KP: 1.6307453110416386
      S00011.hamstrings-pelvis_tilt.KV: 0.06892423239906323
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.044292602247876664
      S00011.glut_max-pelvis_tilt.KP: 2.4205870164337107
      S00011.glut_max-pelvis_tilt.KV: 0.24795075769666886
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.058159493417538344
      S00011.iliopsoas-pelvis_tilt.KP: -5.633609042869621
      S00011.iliopsoas-pelvis_tilt.KV: -1.591450937722019
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.04784893874167377
      S00100.iliopsoas.C0: 0.7251752302670925
      S00100.glut_max.C0: -0.15568886781297958
      S11000.iliopsoas.KL: 0.6994635714915272
      S11000.iliopsoas.L0: 1.9893461368551952
      S11000.iliopsoas-pelvis_tilt.KP: 0.216173409421182
      S11000.iliopsoas-pelvis_tilt.KV: 0.21733254915902928
      S11000.iliopsoas-pelvis_tilt.P0: -0.08142061317416882
      S11000.iliopsoas-hamstrings.KL: -0.18648241820390377
      S11000.iliopsoas-hamstrings.L0: 1.3254250720953662
      S11000.hamstrings.KF: 0.21581880348387866
      S11000.glut_max.KF: 1.259170556379621
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
