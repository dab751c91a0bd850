# CMA-ES distribution mean after generation 85
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08616660849652595
      hip_flexion_r.offset: 0.006344817283487597
      knee_angle_r.offset: 0.025909027923136093
      ankle_angle_r.offset: 0.15040175839399794
      hip_flexion_l.offset: -0.1357807680641514
      knee_angle_l.offset: 0.006511227216848363
      ankle_angle_l.offset: -0.014596125005399248
      stance_load_threshold: 0.13228300074960847
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.46943575094444917
      S11111.tib_ant.L0: 0.6232608958181247
      S11111.tib_ant-soleus.KF: -0.6044493676087599
      S00111.soleus.KF: 1.1626856241878674
      S00111.gastroc.KF: 1.517518348907917
      S00011.vasti.KF: 2.1150526541451327
      S00011.vasti.C0: 0.2598239289048236
      S00011.vasti-knee_angle.pos_max: -0.3464727015446345
      S00011.hamstrings-pelvis_tilt.KP: 2.312986130100245
      S00011.hamstrings-pelvis_tilt.KV: 0.6709534339892824
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.02507991494821408
      S00011.glut_max-pelvis_tilt.KP: 5.300965381834422
      S00011.glut_max-pelvis_tilt.KV: 0.708761919600932
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.006010884316629474
      S00011.iliopsoas-pelvis_tilt.KP: -2.6911129542238985
      S00011.iliopsoas-pelvis_tilt.KV: -0.389546530685129
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.30220562662748446
      S00100.iliopsoas.C0: 0.8449783045672338
      S00100.glut_max.C0: -0.05194370221385899
      S11000.iliopsoas.KL: 0.8715711568318911
      S11000.iliopsoas.L0: 0.6351422585209223
      S11000.iliopsoas-pelvis_tilt.KP: 0.7844772354688174
      S11000.iliopsoas-pelvis_tilt.KV: 0.1495181381670692
      S11000.iliopsoas-pelvis_tilt.P0: -0.0078004672346205645
      S11000.iliopsoas-hamstrings.KL: -0.5059874091095916
      S11000.iliopsoas-hamstrings.L0: 0.973345254586164
      S11000.hamstrings.KF: 0.09231780128193891
      S11000.glut_max.KF: 0.5476473551498007
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
