# CMA-ES distribution mean after generation 41
# made by: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_stage8.yaml --judge nominal --aggregate q75 --popsize 12 --variants 6 --init-noise 0.01 --resample --rel-std 0.03 --delay-jitter 0.001 --push 3 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=1000 --weight speed=1000 --weight fall=1000 --weight strike_sink=400 --weight strike_knee=4 --generations 300 --seed 37 --out runs/reflex/robust/c1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from docs/optimization/robust/healthy_stage8.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.06434719868394398
      hip_flexion_r.offset: 0.0010666339903922135
      knee_angle_r.offset: 0.058510466575279044
      ankle_angle_r.offset: 0.01488675992519016
      hip_flexion_l.offset: 0.08728052117227482
      knee_angle_l.offset: 0.09596388746447883
      ankle_angle_l.offset: 0.12356273659001249
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 1.009049213693757
      S11111.tib_ant.L0: 0.49522596083591586
      S11111.tib_ant-soleus.KF: 0.12691436596249211
      S00111.soleus.KF: 2.1835771403012716
      S00111.gastroc.KF: 6.261024939815087
      S00011.vasti.KF: 0.2540096021372263
      S00011.vasti.C0: 0.3972452911244813
      S00011.vasti-knee_angle.pos_max: -0.3505579713055517
      S00011.hamstrings-pelvis_tilt.KP: 1.5886157751623973
      S00011.hamstrings-pelvis_tilt.KV: 0.12475788463849834
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.06603893015178569
      S00011.glut_max-pelvis_tilt.KP: 2.8976408674232377
      S00011.glut_max-pelvis_tilt.KV: 0.24488526015791032
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.03457880049146383
      S00011.iliopsoas-pelvis_tilt.KP: -5.448739178152303
      S00011.iliopsoas-pelvis_tilt.KV: -1.6506198534988294
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.061426840349921075
      S00100.iliopsoas.C0: 0.7377732888102526
      S00100.glut_max.C0: -0.18403501965945765
      S11000.iliopsoas.KL: 0.7795869090431268
      S11000.iliopsoas.L0: 2.0
      S11000.iliopsoas-pelvis_tilt.KP: 0.23451471986602487
      S11000.iliopsoas-pelvis_tilt.KV: 0.2335844263330099
      S11000.iliopsoas-pelvis_tilt.P0: -0.05896765009721239
      S11000.iliopsoas-hamstrings.KL: -0.18773294442683705
      S11000.iliopsoas-hamstrings.L0: 1.4343689112531306
      S11000.hamstrings.KF: 0.21316023839931872
      S11000.glut_max.KF: 1.1687422942235788
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
