# CMA-ES distribution mean after generation 91
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08650843393620326
      hip_flexion_r.offset: 0.007296468059298716
      knee_angle_r.offset: 0.02258359423654155
      ankle_angle_r.offset: 0.14675526669999708
      hip_flexion_l.offset: -0.13468291373356817
      knee_angle_l.offset: 0.006686771389505918
      ankle_angle_l.offset: -0.012195048100687396
      stance_load_threshold: 0.1273489930742064
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4680191043672565
      S11111.tib_ant.L0: 0.6296390121715955
      S11111.tib_ant-soleus.KF: -0.616088704911071
      S00111.soleus.KF: 1.1902159381783306
      S00111.gastroc.KF: 1.5020103418946533
      S00011.vasti.KF: 2.0776391382492623
      S00011.vasti.C0: 0.2624468169493364
      S00011.vasti-knee_angle.pos_max: -0.33887225944771393
      S00011.hamstrings-pelvis_tilt.KP: 2.261645455241425
      S00011.hamstrings-pelvis_tilt.KV: 0.6789974038609716
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.0174579058963569
      S00011.glut_max-pelvis_tilt.KP: 5.302603850380165
      S00011.glut_max-pelvis_tilt.KV: 0.6972733639816586
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.008473270691473987
      S00011.iliopsoas-pelvis_tilt.KP: -2.690744600776691
      S00011.iliopsoas-pelvis_tilt.KV: -0.40122272367516076
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.3044316095051062
      S00100.iliopsoas.C0: 0.8440493376527741
      S00100.glut_max.C0: -0.04803461044721085
      S11000.iliopsoas.KL: 0.8652096477162855
      S11000.iliopsoas.L0: 0.6189644959638246
      S11000.iliopsoas-pelvis_tilt.KP: 0.7784102735712892
      S11000.iliopsoas-pelvis_tilt.KV: 0.1563600241127701
      S11000.iliopsoas-pelvis_tilt.P0: -0.010918825637668626
      S11000.iliopsoas-hamstrings.KL: -0.501884429501601
      S11000.iliopsoas-hamstrings.L0: 0.9686713031944497
      S11000.hamstrings.KF: 0.09234732518713526
      S11000.glut_max.KF: 0.5331016395784849
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
