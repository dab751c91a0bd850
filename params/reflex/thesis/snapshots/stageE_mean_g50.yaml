# CMA-ES distribution mean after generation 50
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 3 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/stageC.mean.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 8 --nthread 2 --out params/reflex/thesis/stageE.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageC.mean.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07041078847642501
      hip_flexion_r.offset: 0.03345721111350532
      knee_angle_r.offset: 0.012410671623038275
      ankle_angle_r.offset: 0.10971922942815514
      hip_flexion_l.offset: -0.12828618701957062
      knee_angle_l.offset: 0.01109010678219774
      ankle_angle_l.offset: 0.011223662245644752
      stance_load_threshold: 0.14910761347494594
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4808778573627483
      S11111.tib_ant.L0: 0.5672534643795598
      S11111.tib_ant-soleus.KF: -0.7465380367040564
      S00111.soleus.KF: 1.1580560105120878
      S00111.gastroc.KF: 1.53256043054608
      S00011.vasti.KF: 2.2289235092178212
      S00011.vasti.C0: 0.23138047163972522
      S00011.vasti-knee_angle.pos_max: -0.3097715095620111
      S00011.hamstrings-pelvis_tilt.KP: 2.045123764415369
      S00011.hamstrings-pelvis_tilt.KV: 0.7328682117030026
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.012853784937665706
      S00011.glut_max-pelvis_tilt.KP: 3.918529122273058
      S00011.glut_max-pelvis_tilt.KV: 0.7038825008152325
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.022657035416590192
      S00011.iliopsoas-pelvis_tilt.KP: -2.750087455137759
      S00011.iliopsoas-pelvis_tilt.KV: -0.39458857692490873
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2878242680904
      S00100.iliopsoas.C0: 0.832057279437697
      S00100.glut_max.C0: -0.029966003309282535
      S11000.iliopsoas.KL: 0.6896502722391201
      S11000.iliopsoas.L0: 0.7409600411805249
      S11000.iliopsoas-pelvis_tilt.KP: 0.7167535043747453
      S11000.iliopsoas-pelvis_tilt.KV: 0.11826172781049221
      S11000.iliopsoas-pelvis_tilt.P0: 0.03887176067673748
      S11000.iliopsoas-hamstrings.KL: -0.5341372745122347
      S11000.iliopsoas-hamstrings.L0: 1.1408264363735319
      S11000.hamstrings.KF: 0.12543526541336042
      S11000.glut_max.KF: 0.4553546604315376
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
