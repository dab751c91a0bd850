# short_hamstring's own reflex set on the default physics (params/physics.yaml: thesis): the issue's fallback reading
# (SCONE's practice for a pathological gait): searched from the shared healthy set (healthy.yaml beside this file) with a
# proximity term to its gains, because on the shared set short_hamstring falls 1 of 10 x 10 s at 0.01 rad noise.
# The CMA-ES mean after generation 40 (params/reflex/thesis/own/short_hamstring.mean.yaml), copied as it is; its
# --init params/reflex/thesis.yaml is healthy.yaml beside this file, since moved here:
# made by: exo-gait optimize-reflex --condition short_hamstring --objective patient --init params/reflex/thesis.yaml --proximity 1 --variants 4 --resample --popsize 12 --rel-std 0.02 --generations 40 --duration 10 --seed 1 --nthread 2 --out params/reflex/thesis/own/short_hamstring.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07488715924061645
      hip_flexion_r.offset: -0.008175815500534454
      knee_angle_r.offset: -0.0104228486925418
      ankle_angle_r.offset: 0.13637369705487487
      hip_flexion_l.offset: -0.09729843863636545
      knee_angle_l.offset: -0.03043002603541208
      ankle_angle_l.offset: -0.06946766629845304
      stance_load_threshold: 0.16822257197572418
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.5255153160116534
      S11111.tib_ant.L0: 0.555270704580056
      S11111.tib_ant-soleus.KF: -0.6301318827859781
      S00111.soleus.KF: 1.2545928657919616
      S00111.gastroc.KF: 1.3057992682188437
      S00011.vasti.KF: 1.9924921468899004
      S00011.vasti.C0: 0.24692625422826137
      S00011.vasti-knee_angle.pos_max: -0.274205139319613
      S00011.hamstrings-pelvis_tilt.KP: 2.17335457083291
      S00011.hamstrings-pelvis_tilt.KV: 0.7087987687933226
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: 0.03213029627777056
      S00011.glut_max-pelvis_tilt.KP: 4.833522859744388
      S00011.glut_max-pelvis_tilt.KV: 0.756022583502748
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.007284685794064882
      S00011.iliopsoas-pelvis_tilt.KP: -2.7418238745371384
      S00011.iliopsoas-pelvis_tilt.KV: -0.39393679565642914
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.28199015880683964
      S00100.iliopsoas.C0: 0.8455907423273021
      S00100.glut_max.C0: -0.04085696363409255
      S11000.iliopsoas.KL: 0.7728952760676775
      S11000.iliopsoas.L0: 0.5801726732177702
      S11000.iliopsoas-pelvis_tilt.KP: 0.8707255410239628
      S11000.iliopsoas-pelvis_tilt.KV: 0.1556829722035536
      S11000.iliopsoas-pelvis_tilt.P0: 0.019770076204217783
      S11000.iliopsoas-hamstrings.KL: -0.50977824621531
      S11000.iliopsoas-hamstrings.L0: 1.0239582440497763
      S11000.hamstrings.KF: 0.09607152864793164
      S11000.glut_max.KF: 0.5923113655991875
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
