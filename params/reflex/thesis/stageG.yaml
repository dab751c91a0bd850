# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 12, score 103.4747
# {"fall": 0.0, "speed": 13.5467, "effort": 1.2805, "grf": 12.9338, "knee_limit": 0.8906, "asymmetry": 0.0, "ranges": 10.7399, "stance": 0.0, "strike": 0.0, "stride": 14.0867, "total": 103.4747, "fell": 0.0, "perturbed": 30.1433, "perturbed.fell": 0.0, "short_hamstring": 7.4214, "short_hamstring.fell": 0.0, "weak_hamstring": 8.6482, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 3.7837, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07783751701394472
      hip_flexion_r.offset: 0.02422729092966338
      knee_angle_r.offset: 0.014145147429829861
      ankle_angle_r.offset: 0.10583560095608163
      hip_flexion_l.offset: -0.11656720027171072
      knee_angle_l.offset: 0.030603848772368047
      ankle_angle_l.offset: 0.0028365074369099278
      stance_load_threshold: 0.14226031777591447
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4806042948721757
      S11111.tib_ant.L0: 0.5744206947496626
      S11111.tib_ant-soleus.KF: -0.6763018782558492
      S00111.soleus.KF: 1.2091653422263537
      S00111.gastroc.KF: 1.5255966987382332
      S00011.vasti.KF: 2.40325314553469
      S00011.vasti.C0: 0.222778330598947
      S00011.vasti-knee_angle.pos_max: -0.3328632296617158
      S00011.hamstrings-pelvis_tilt.KP: 1.9936628760641124
      S00011.hamstrings-pelvis_tilt.KV: 0.7755602860750096
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.00626411711068426
      S00011.glut_max-pelvis_tilt.KP: 4.565075476034544
      S00011.glut_max-pelvis_tilt.KV: 0.5959056276658162
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.025146925874697183
      S00011.iliopsoas-pelvis_tilt.KP: -2.900481728332319
      S00011.iliopsoas-pelvis_tilt.KV: -0.44466805260607023
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2876030388893058
      S00100.iliopsoas.C0: 0.8773674473700491
      S00100.glut_max.C0: -0.02674885766190052
      S11000.iliopsoas.KL: 0.742055055421068
      S11000.iliopsoas.L0: 0.6991447658855319
      S11000.iliopsoas-pelvis_tilt.KP: 0.6652703377842933
      S11000.iliopsoas-pelvis_tilt.KV: 0.12873248917297175
      S11000.iliopsoas-pelvis_tilt.P0: 0.02836584141409621
      S11000.iliopsoas-hamstrings.KL: -0.5422291283008305
      S11000.iliopsoas-hamstrings.L0: 1.0854820328203034
      S11000.hamstrings.KF: 0.12420620640862473
      S11000.glut_max.KF: 0.4270585201423521
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
