# CMA-ES distribution mean after generation 89
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08342277978819043
      hip_flexion_r.offset: 0.012735791800235461
      knee_angle_r.offset: 0.024703169246795324
      ankle_angle_r.offset: 0.14723196406422703
      hip_flexion_l.offset: -0.13853043296847023
      knee_angle_l.offset: 0.005352120162176758
      ankle_angle_l.offset: -0.012688555977728305
      stance_load_threshold: 0.1297051436235291
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4639416692087619
      S11111.tib_ant.L0: 0.6274543336731806
      S11111.tib_ant-soleus.KF: -0.6166728541467398
      S00111.soleus.KF: 1.1487282672967778
      S00111.gastroc.KF: 1.5085105738943374
      S00011.vasti.KF: 2.0853724209110935
      S00011.vasti.C0: 0.25769997188281724
      S00011.vasti-knee_angle.pos_max: -0.34113997925665523
      S00011.hamstrings-pelvis_tilt.KP: 2.2708186873683593
      S00011.hamstrings-pelvis_tilt.KV: 0.6876345392767383
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.019875782410254214
      S00011.glut_max-pelvis_tilt.KP: 5.274696698471927
      S00011.glut_max-pelvis_tilt.KV: 0.7027964255858449
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.006632364336316421
      S00011.iliopsoas-pelvis_tilt.KP: -2.7291350932128893
      S00011.iliopsoas-pelvis_tilt.KV: -0.4053415257253618
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.30740516029709336
      S00100.iliopsoas.C0: 0.8418883141348489
      S00100.glut_max.C0: -0.056127753441812776
      S11000.iliopsoas.KL: 0.8701366044275378
      S11000.iliopsoas.L0: 0.6414365306175986
      S11000.iliopsoas-pelvis_tilt.KP: 0.7709888773141815
      S11000.iliopsoas-pelvis_tilt.KV: 0.15151620858242823
      S11000.iliopsoas-pelvis_tilt.P0: -0.010479610952458314
      S11000.iliopsoas-hamstrings.KL: -0.497314610992824
      S11000.iliopsoas-hamstrings.L0: 0.9794835086731435
      S11000.hamstrings.KF: 0.0931014285582113
      S11000.glut_max.KF: 0.5321181793998369
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
