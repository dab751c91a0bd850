# CMA-ES distribution mean after generation 53
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08136325857783339
      hip_flexion_r.offset: 0.006854255569815828
      knee_angle_r.offset: 0.021578177285578287
      ankle_angle_r.offset: 0.13187691544240493
      hip_flexion_l.offset: -0.12675523296716665
      knee_angle_l.offset: 0.01400735066132759
      ankle_angle_l.offset: -0.016315504887465845
      stance_load_threshold: 0.12993677880365134
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.46556413124584395
      S11111.tib_ant.L0: 0.6060444405406672
      S11111.tib_ant-soleus.KF: -0.6508514301146116
      S00111.soleus.KF: 1.1927304878058493
      S00111.gastroc.KF: 1.5347980486789112
      S00011.vasti.KF: 2.0304205564561206
      S00011.vasti.C0: 0.2564509380956628
      S00011.vasti-knee_angle.pos_max: -0.34857787093727355
      S00011.hamstrings-pelvis_tilt.KP: 2.379300992742523
      S00011.hamstrings-pelvis_tilt.KV: 0.6992665123454932
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.029594261731561676
      S00011.glut_max-pelvis_tilt.KP: 4.959464078135833
      S00011.glut_max-pelvis_tilt.KV: 0.6964552257868578
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.010126682486781838
      S00011.iliopsoas-pelvis_tilt.KP: -2.887990906978896
      S00011.iliopsoas-pelvis_tilt.KV: -0.4193822979461221
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.3057022137563466
      S00100.iliopsoas.C0: 0.9118391652645879
      S00100.glut_max.C0: -0.05188386524372893
      S11000.iliopsoas.KL: 0.8106189745764444
      S11000.iliopsoas.L0: 0.6404462765646535
      S11000.iliopsoas-pelvis_tilt.KP: 0.7874837173120017
      S11000.iliopsoas-pelvis_tilt.KV: 0.1351001389620212
      S11000.iliopsoas-pelvis_tilt.P0: 0.00866872197507387
      S11000.iliopsoas-hamstrings.KL: -0.5047384189201329
      S11000.iliopsoas-hamstrings.L0: 1.0000902761748784
      S11000.hamstrings.KF: 0.11792272713948193
      S11000.glut_max.KF: 0.5131344520756844
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
