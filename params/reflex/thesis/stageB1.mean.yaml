# CMA-ES distribution mean after generation 118
# made by: exo-gait optimize-reflex --condition healthy --objective patient --model short_hamstring --model weak_iliopsoas --model hamstrings.fmax=0.6 --model weak_hamstring --init params/reflex/thesis/stageA.yaml --popsize 24 --variants 1 --rel-std 0.1 --generations 300 --duration 10 --seed 5 --nthread 2 --out params/reflex/thesis/stageB1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageA.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.09299689316307741
      hip_flexion_r.offset: 0.005258571147958881
      knee_angle_r.offset: 0.025064746402727895
      ankle_angle_r.offset: 0.1312861401962546
      hip_flexion_l.offset: -0.14240316957839147
      knee_angle_l.offset: 0.0530994850974273
      ankle_angle_l.offset: -0.014111140780813942
      stance_load_threshold: 0.14666223528582517
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.45172526182062284
      S11111.tib_ant.L0: 0.5360044618654949
      S11111.tib_ant-soleus.KF: -0.8122001545516626
      S00111.soleus.KF: 0.9800289140438945
      S00111.gastroc.KF: 1.6757486742422285
      S00011.vasti.KF: 2.4735179240035956
      S00011.vasti.C0: 0.22385483237296733
      S00011.vasti-knee_angle.pos_max: -0.267104173334249
      S00011.hamstrings-pelvis_tilt.KP: 2.766512326237815
      S00011.hamstrings-pelvis_tilt.KV: 0.6208522449726237
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.041388529885748856
      S00011.glut_max-pelvis_tilt.KP: 3.0672616101156356
      S00011.glut_max-pelvis_tilt.KV: 0.7182385190704921
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.022606718501128116
      S00011.iliopsoas-pelvis_tilt.KP: -2.4311224589675473
      S00011.iliopsoas-pelvis_tilt.KV: -0.3955121545380003
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2293184603427429
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.016938966058360226
      S11000.iliopsoas.KL: 0.5399674518308988
      S11000.iliopsoas.L0: 0.7744400420464097
      S11000.iliopsoas-pelvis_tilt.KP: 0.8224990794028869
      S11000.iliopsoas-pelvis_tilt.KV: 0.14400168118896944
      S11000.iliopsoas-pelvis_tilt.P0: 0.05103078693446504
      S11000.iliopsoas-hamstrings.KL: -0.3881680618831711
      S11000.iliopsoas-hamstrings.L0: 1.054048741875173
      S11000.hamstrings.KF: 0.11410785842977436
      S11000.glut_max.KF: 0.3770742817066941
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
