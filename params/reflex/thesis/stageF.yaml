# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 2, score 133.7444
# {"fall": 0.0, "speed": 15.4336, "effort": 1.2156, "grf": 10.901, "knee_limit": 1.3932, "asymmetry": 0.0, "ranges": 10.5252, "stance": 0.0, "strike": 0.0, "total": 133.7444, "fell": 0.0, "perturbed": 28.7216, "perturbed.fell": 0.0, "short_hamstring": 5.2913, "short_hamstring.fell": 0.0, "weak_hamstring": 56.1853, "weak_hamstring.fell": 1.0, "weak_iliopsoas": 4.0774, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 9 --nthread 2 --out params/reflex/thesis/stageF.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07036599909266893
      hip_flexion_r.offset: 0.02541007187340852
      knee_angle_r.offset: 0.025668037377388292
      ankle_angle_r.offset: 0.11962006669021437
      hip_flexion_l.offset: -0.13454537327798596
      knee_angle_l.offset: -0.0011898559964456691
      ankle_angle_l.offset: -0.0027937717518466574
      stance_load_threshold: 0.13379554280641676
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4543920114208893
      S11111.tib_ant.L0: 0.615631526865949
      S11111.tib_ant-soleus.KF: -0.6934517552480582
      S00111.soleus.KF: 1.1949270346131757
      S00111.gastroc.KF: 1.489331538291676
      S00011.vasti.KF: 2.098945866251434
      S00011.vasti.C0: 0.24611931091621314
      S00011.vasti-knee_angle.pos_max: -0.3145797362669628
      S00011.hamstrings-pelvis_tilt.KP: 2.184888223917613
      S00011.hamstrings-pelvis_tilt.KV: 0.7657220030722836
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.02769551699882408
      S00011.glut_max-pelvis_tilt.KP: 4.124556516645594
      S00011.glut_max-pelvis_tilt.KV: 0.7077628412613518
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.028204539527679477
      S00011.iliopsoas-pelvis_tilt.KP: -2.6767393231848082
      S00011.iliopsoas-pelvis_tilt.KV: -0.4213549931992567
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.29348462230654804
      S00100.iliopsoas.C0: 0.7953495446399933
      S00100.glut_max.C0: -0.028472848508578057
      S11000.iliopsoas.KL: 0.6685971751464399
      S11000.iliopsoas.L0: 0.7502580656021689
      S11000.iliopsoas-pelvis_tilt.KP: 0.7411710204772785
      S11000.iliopsoas-pelvis_tilt.KV: 0.10983931360520813
      S11000.iliopsoas-pelvis_tilt.P0: 0.03088318576025727
      S11000.iliopsoas-hamstrings.KL: -0.5469132380280927
      S11000.iliopsoas-hamstrings.L0: 1.1533249878148382
      S11000.hamstrings.KF: 0.11700778625230722
      S11000.glut_max.KF: 0.4732639227017826
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
