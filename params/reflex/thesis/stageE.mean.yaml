# CMA-ES distribution mean after generation 23
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 3 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/stageC.mean.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 8 --nthread 2 --out params/reflex/thesis/stageE.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageC.mean.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.097746709769304
      hip_flexion_r.offset: 0.012334897775152644
      knee_angle_r.offset: -0.012557914963724374
      ankle_angle_r.offset: 0.11318975170321267
      hip_flexion_l.offset: -0.13747294960293385
      knee_angle_l.offset: 0.01200403558861727
      ankle_angle_l.offset: -0.0036394612630809165
      stance_load_threshold: 0.14530491256228806
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4684104945166754
      S11111.tib_ant.L0: 0.5993143801773464
      S11111.tib_ant-soleus.KF: -0.7244314484793747
      S00111.soleus.KF: 1.0589259273479625
      S00111.gastroc.KF: 1.5648087777103006
      S00011.vasti.KF: 2.2436246402272797
      S00011.vasti.C0: 0.26511141953441586
      S00011.vasti-knee_angle.pos_max: -0.28095813197130626
      S00011.hamstrings-pelvis_tilt.KP: 2.077757941176312
      S00011.hamstrings-pelvis_tilt.KV: 0.7244075746849371
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.028439965681405128
      S00011.glut_max-pelvis_tilt.KP: 4.0024088896415595
      S00011.glut_max-pelvis_tilt.KV: 0.6436416118467516
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.02175801230341759
      S00011.iliopsoas-pelvis_tilt.KP: -2.5233508872935357
      S00011.iliopsoas-pelvis_tilt.KV: -0.38844161322223797
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.27548297028756014
      S00100.iliopsoas.C0: 0.7956243188646107
      S00100.glut_max.C0: -0.05448306226084497
      S11000.iliopsoas.KL: 0.7140040556608089
      S11000.iliopsoas.L0: 0.7106563560415078
      S11000.iliopsoas-pelvis_tilt.KP: 0.6933456413150536
      S11000.iliopsoas-pelvis_tilt.KV: 0.12535983026560005
      S11000.iliopsoas-pelvis_tilt.P0: 0.03436101444347453
      S11000.iliopsoas-hamstrings.KL: -0.5467380130512216
      S11000.iliopsoas-hamstrings.L0: 1.1286185203304384
      S11000.hamstrings.KF: 0.10602067739286161
      S11000.glut_max.KF: 0.44433565403113634
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
