# CMA-ES distribution mean after generation 14
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 4 --perturb-around all --perturb-fmax 0.2 --perturb-lopt 0.08 --init params/reflex/thesis/stageC.mean.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 7 --nthread 2 --out params/reflex/thesis/stageD.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageC.mean.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.09263270627386545
      hip_flexion_r.offset: 0.01605809316728063
      knee_angle_r.offset: 0.03923996505934268
      ankle_angle_r.offset: 0.12601905985533987
      hip_flexion_l.offset: -0.16129824591895425
      knee_angle_l.offset: 0.04603484242007613
      ankle_angle_l.offset: 0.014297860285572816
      stance_load_threshold: 0.15882733656161013
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4121860086635162
      S11111.tib_ant.L0: 0.5722239921782156
      S11111.tib_ant-soleus.KF: -0.637258188194481
      S00111.soleus.KF: 1.105699987351033
      S00111.gastroc.KF: 1.5017734331754287
      S00011.vasti.KF: 2.347057031929006
      S00011.vasti.C0: 0.2240341257215148
      S00011.vasti-knee_angle.pos_max: -0.30125177557479493
      S00011.hamstrings-pelvis_tilt.KP: 2.388279169809843
      S00011.hamstrings-pelvis_tilt.KV: 0.6208967242067899
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.023170758660494985
      S00011.glut_max-pelvis_tilt.KP: 3.44253401929415
      S00011.glut_max-pelvis_tilt.KV: 0.5681211497083339
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.016728132426260728
      S00011.iliopsoas-pelvis_tilt.KP: -2.4534859646067537
      S00011.iliopsoas-pelvis_tilt.KV: -0.36062773986558855
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.28055966684456685
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.01398728234467212
      S11000.iliopsoas.KL: 0.7110168056609077
      S11000.iliopsoas.L0: 0.694575545724812
      S11000.iliopsoas-pelvis_tilt.KP: 0.638882526220184
      S11000.iliopsoas-pelvis_tilt.KV: 0.11155481797156913
      S11000.iliopsoas-pelvis_tilt.P0: 0.03798320927085787
      S11000.iliopsoas-hamstrings.KL: -0.576070977381419
      S11000.iliopsoas-hamstrings.L0: 1.1032083813101015
      S11000.hamstrings.KF: 0.10203519565856665
      S11000.glut_max.KF: 0.44312056870309496
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
