# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 53, score 68.9153
# {"fall": 0.0, "speed": 17.9432, "effort": 1.0632, "grf": 8.8088, "knee_limit": 0.4635, "asymmetry": 0.0, "ranges": 8.9807, "stance": 0.0, "strike": 0.0, "total": 68.9153, "fell": 0.0, "perturbed": 10.8204, "perturbed.fell": 0.0, "short_hamstring": 7.2153, "short_hamstring.fell": 0.0, "weak_hamstring": 9.7449, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 3.8753, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 3 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/stageC.mean.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 8 --nthread 2 --out params/reflex/thesis/stageE.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageC.mean.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07294230092279946
      hip_flexion_r.offset: 0.018980946472793997
      knee_angle_r.offset: 0.008180485948542919
      ankle_angle_r.offset: 0.1126292607173093
      hip_flexion_l.offset: -0.13601461179343474
      knee_angle_l.offset: 0.0036796680821916464
      ankle_angle_l.offset: 0.006491173125071085
      stance_load_threshold: 0.14961415244282972
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.45559145563683007
      S11111.tib_ant.L0: 0.6051646270968772
      S11111.tib_ant-soleus.KF: -0.7541361029481833
      S00111.soleus.KF: 1.1864003371326788
      S00111.gastroc.KF: 1.5696240478986327
      S00011.vasti.KF: 2.114427298860278
      S00011.vasti.C0: 0.21119067753618667
      S00011.vasti-knee_angle.pos_max: -0.3122355291544545
      S00011.hamstrings-pelvis_tilt.KP: 2.0920887401780597
      S00011.hamstrings-pelvis_tilt.KV: 0.7661396593937623
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.018931311111610803
      S00011.glut_max-pelvis_tilt.KP: 3.992427504159154
      S00011.glut_max-pelvis_tilt.KV: 0.6763446327558534
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.024242199770053395
      S00011.iliopsoas-pelvis_tilt.KP: -2.698440913448929
      S00011.iliopsoas-pelvis_tilt.KV: -0.4141619681193183
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2810740365204225
      S00100.iliopsoas.C0: 0.7905479262854782
      S00100.glut_max.C0: -0.03536894821490556
      S11000.iliopsoas.KL: 0.7276543217390302
      S11000.iliopsoas.L0: 0.7564212437645335
      S11000.iliopsoas-pelvis_tilt.KP: 0.7360386224975214
      S11000.iliopsoas-pelvis_tilt.KV: 0.12350257827188403
      S11000.iliopsoas-pelvis_tilt.P0: 0.03900994564808664
      S11000.iliopsoas-hamstrings.KL: -0.5550070969744697
      S11000.iliopsoas-hamstrings.L0: 1.1157220279501674
      S11000.hamstrings.KF: 0.10641243536955346
      S11000.glut_max.KF: 0.45969811732871785
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
