# CMA-ES distribution mean after generation 37
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 9 --nthread 2 --out params/reflex/thesis/stageF.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07029877024058336
      hip_flexion_r.offset: -0.0005122978020162504
      knee_angle_r.offset: 0.029160685001714058
      ankle_angle_r.offset: 0.10852745976038371
      hip_flexion_l.offset: -0.12106556384940229
      knee_angle_l.offset: -0.004762994832071033
      ankle_angle_l.offset: 0.03651491881092989
      stance_load_threshold: 0.137472097867322
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4462202764810212
      S11111.tib_ant.L0: 0.5795610752410598
      S11111.tib_ant-soleus.KF: -0.7805173268628071
      S00111.soleus.KF: 1.1968801727271718
      S00111.gastroc.KF: 1.6344134493601765
      S00011.vasti.KF: 2.305914665445033
      S00011.vasti.C0: 0.2434881523136343
      S00011.vasti-knee_angle.pos_max: -0.2656133505224967
      S00011.hamstrings-pelvis_tilt.KP: 2.3933686408123007
      S00011.hamstrings-pelvis_tilt.KV: 0.7606212328788169
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.0069830594593798916
      S00011.glut_max-pelvis_tilt.KP: 4.199930723328574
      S00011.glut_max-pelvis_tilt.KV: 0.6608202441333273
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.03324483472718829
      S00011.iliopsoas-pelvis_tilt.KP: -2.814037885895254
      S00011.iliopsoas-pelvis_tilt.KV: -0.43010152377324073
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.26270087608333914
      S00100.iliopsoas.C0: 0.7694577008597208
      S00100.glut_max.C0: -0.014575623406820575
      S11000.iliopsoas.KL: 0.8094700334978242
      S11000.iliopsoas.L0: 0.8020895997516398
      S11000.iliopsoas-pelvis_tilt.KP: 0.7720894419628128
      S11000.iliopsoas-pelvis_tilt.KV: 0.12285220737625148
      S11000.iliopsoas-pelvis_tilt.P0: 0.03466621233930078
      S11000.iliopsoas-hamstrings.KL: -0.4827254337716086
      S11000.iliopsoas-hamstrings.L0: 1.2070528064080404
      S11000.hamstrings.KF: 0.11177727795852077
      S11000.glut_max.KF: 0.47764544973387624
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
