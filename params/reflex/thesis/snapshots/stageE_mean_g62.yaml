# CMA-ES distribution mean after generation 62
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 3 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/stageC.mean.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 8 --nthread 2 --out params/reflex/thesis/stageE.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageC.mean.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07559138823454342
      hip_flexion_r.offset: 0.021136580016699297
      knee_angle_r.offset: 0.01461199030379191
      ankle_angle_r.offset: 0.10778073378186095
      hip_flexion_l.offset: -0.13208036134801382
      knee_angle_l.offset: 0.009326260683166627
      ankle_angle_l.offset: 0.004262401065849638
      stance_load_threshold: 0.14549361802435481
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.47072283827254563
      S11111.tib_ant.L0: 0.5865186459013677
      S11111.tib_ant-soleus.KF: -0.7569769754162319
      S00111.soleus.KF: 1.171438215144045
      S00111.gastroc.KF: 1.501570073091452
      S00011.vasti.KF: 2.12563910499379
      S00011.vasti.C0: 0.22189957274802913
      S00011.vasti-knee_angle.pos_max: -0.2991244417323511
      S00011.hamstrings-pelvis_tilt.KP: 2.162590940287688
      S00011.hamstrings-pelvis_tilt.KV: 0.7731880073191967
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.022963729309857853
      S00011.glut_max-pelvis_tilt.KP: 4.065721063866765
      S00011.glut_max-pelvis_tilt.KV: 0.6423626901576543
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.032804309501931875
      S00011.iliopsoas-pelvis_tilt.KP: -2.769187633602244
      S00011.iliopsoas-pelvis_tilt.KV: -0.40786217533378133
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2865065200889542
      S00100.iliopsoas.C0: 0.8038982969302451
      S00100.glut_max.C0: -0.027138169196195022
      S11000.iliopsoas.KL: 0.7099070272603335
      S11000.iliopsoas.L0: 0.713899717038696
      S11000.iliopsoas-pelvis_tilt.KP: 0.7239337915185771
      S11000.iliopsoas-pelvis_tilt.KV: 0.11542943634816627
      S11000.iliopsoas-pelvis_tilt.P0: 0.035702851655814195
      S11000.iliopsoas-hamstrings.KL: -0.5461674773336863
      S11000.iliopsoas-hamstrings.L0: 1.1265541514320394
      S11000.hamstrings.KF: 0.11056360019867967
      S11000.glut_max.KF: 0.4778341340836435
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
