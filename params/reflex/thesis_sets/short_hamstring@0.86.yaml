# short_hamstring@0.86's own reflex set on the default physics (params/physics.yaml: thesis): a neighbour between
# short_hamstring.yaml (l_opt x 0.8) and healthy.yaml (x 1), so that every severity between walks (exo_gait.control.reflex_params.
# severity_sets interpolates a severity's gains between its two nearest sets). Interpolated, 0.84-0.90 fell; with it, 0.82-0.98 walk.
# Searched from the interpolated gains (params/reflex/thesis/own/short_hamstring@0.86.init.yaml) with proximity 1;
# the CMA-ES mean after generation 40 (params/reflex/thesis/own/short_hamstring@0.86.mean.yaml), copied as it is:
# made by: exo-gait optimize-reflex --condition short_hamstring@0.86 --objective patient --init params/reflex/thesis/own/short_hamstring@0.86.init.yaml --proximity 1 --variants 4 --resample --popsize 12 --rel-std 0.02 --generations 40 --duration 10 --seed 1 --nthread 1 --out params/reflex/thesis/own/short_hamstring@0.86.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/own/short_hamstring@0.86.init.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.057930404387372916
      hip_flexion_r.offset: -0.028589055416180342
      knee_angle_r.offset: -0.008465038398608167
      ankle_angle_r.offset: 0.1304309983686071
      hip_flexion_l.offset: -0.13481728356147119
      knee_angle_l.offset: -0.012907424313602811
      ankle_angle_l.offset: -0.07565316579944041
      stance_load_threshold: 0.18619933515394815
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.5324324346771603
      S11111.tib_ant.L0: 0.5562951334834846
      S11111.tib_ant-soleus.KF: -0.6622466992665674
      S00111.soleus.KF: 1.2555737344473752
      S00111.gastroc.KF: 1.444970854117164
      S00011.vasti.KF: 1.8827392518374677
      S00011.vasti.C0: 0.2841119462349526
      S00011.vasti-knee_angle.pos_max: -0.3302543945976394
      S00011.hamstrings-pelvis_tilt.KP: 2.521115124803008
      S00011.hamstrings-pelvis_tilt.KV: 0.729927781924846
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.00920854231157001
      S00011.glut_max-pelvis_tilt.KP: 4.419118803803545
      S00011.glut_max-pelvis_tilt.KV: 0.8070697122292617
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.024943042357745457
      S00011.iliopsoas-pelvis_tilt.KP: -2.4860463593538964
      S00011.iliopsoas-pelvis_tilt.KV: -0.4414623045346219
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.3511633854601499
      S00100.iliopsoas.C0: 0.864830472074
      S00100.glut_max.C0: -0.03599958694362011
      S11000.iliopsoas.KL: 0.836437657748287
      S11000.iliopsoas.L0: 0.5847602061138375
      S11000.iliopsoas-pelvis_tilt.KP: 0.7544488198721768
      S11000.iliopsoas-pelvis_tilt.KV: 0.15290070095054156
      S11000.iliopsoas-pelvis_tilt.P0: 0.02314591952123347
      S11000.iliopsoas-hamstrings.KL: -0.5327585220836586
      S11000.iliopsoas-hamstrings.L0: 1.062697951504666
      S11000.hamstrings.KF: 0.14040256792142577
      S11000.glut_max.KF: 0.5271286041983433
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
