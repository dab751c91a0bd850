# CMA-ES distribution mean after generation 2
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 9 --nthread 2 --out params/reflex/thesis/stageF.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.06779123473200355
      hip_flexion_r.offset: 0.023958249567244953
      knee_angle_r.offset: 0.0245127850985064
      ankle_angle_r.offset: 0.1157742678864246
      hip_flexion_l.offset: -0.13655890598520795
      knee_angle_l.offset: 0.0018283142191162418
      ankle_angle_l.offset: 0.0021171000871942213
      stance_load_threshold: 0.14445344378345001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.46322548879966546
      S11111.tib_ant.L0: 0.6070402910416501
      S11111.tib_ant-soleus.KF: -0.7645322119770148
      S00111.soleus.KF: 1.1689916049391433
      S00111.gastroc.KF: 1.5395475476577531
      S00011.vasti.KF: 2.19848479193206
      S00011.vasti.C0: 0.23019017747625176
      S00011.vasti-knee_angle.pos_max: -0.2947283624278672
      S00011.hamstrings-pelvis_tilt.KP: 2.1332871540242935
      S00011.hamstrings-pelvis_tilt.KV: 0.7622560624147969
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.022518630396374653
      S00011.glut_max-pelvis_tilt.KP: 4.182139070124117
      S00011.glut_max-pelvis_tilt.KV: 0.6597213041919968
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.029202554548360293
      S00011.iliopsoas-pelvis_tilt.KP: -2.7448820159825496
      S00011.iliopsoas-pelvis_tilt.KV: -0.4220878787227107
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.29371032060893304
      S00100.iliopsoas.C0: 0.812872321709711
      S00100.glut_max.C0: -0.03264751127975177
      S11000.iliopsoas.KL: 0.6894868621906436
      S11000.iliopsoas.L0: 0.7279525538432076
      S11000.iliopsoas-pelvis_tilt.KP: 0.7285915467511351
      S11000.iliopsoas-pelvis_tilt.KV: 0.11348923424612697
      S11000.iliopsoas-pelvis_tilt.P0: 0.03659730745393821
      S11000.iliopsoas-hamstrings.KL: -0.5421042277851366
      S11000.iliopsoas-hamstrings.L0: 1.1059896031106742
      S11000.hamstrings.KF: 0.11032730837586296
      S11000.glut_max.KF: 0.4802648844149784
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
