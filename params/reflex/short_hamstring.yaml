# exo_gait reflex parameters for condition 'short_hamstring', CMA-ES generation 20, score 6.0480
# {"fall": 0.0, "speed": 0.0, "effort": 1.8776, "grf": 3.6398, "knee_limit": 0.5306, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "total": 6.048}
# made by: exo-gait optimize-reflex --condition short_hamstring --objective patient --init runs/reflex/patients/short_hamstring.search.yaml --generations 20 --popsize 16 --seed 2 --duration 20 --variants 2 --rel-std 0.05 --nthread 1 --out runs/reflex/patients/short_hamstring.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/patients/short_hamstring.search.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.0715018244204518
      hip_flexion_r.offset: 0.03403704946971806
      knee_angle_r.offset: 0.032184451215315456
      ankle_angle_r.offset: 0.007349386766343256
      hip_flexion_l.offset: 0.08617098976831407
      knee_angle_l.offset: 0.1561031607209396
      ankle_angle_l.offset: 0.1218039987029352
      stance_load_threshold: 0.0023627097433201426
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 1.0514528900149556
      S11111.tib_ant.L0: 0.6868332543276859
      S11111.tib_ant-soleus.KF: 0.20202475998227098
      S00111.soleus.KF: 1.4984510572155962
      S00111.gastroc.KF: 9.162093639994541
      S00011.vasti.KF: 0.2764189191560334
      S00011.vasti.C0: 0.4592263538437759
      S00011.vasti-knee_angle.pos_max: -0.5182566424152399
      S00011.hamstrings-pelvis_tilt.KP: 1.2220103475468387
      S00011.hamstrings-pelvis_tilt.KV: 0.15931763362791979
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.018931120704670866
      S00011.glut_max-pelvis_tilt.KP: 2.7053975729242516
      S00011.glut_max-pelvis_tilt.KV: 0.015325334641654245
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.05344623603690689
      S00011.iliopsoas-pelvis_tilt.KP: -7.7063734446840995
      S00011.iliopsoas-pelvis_tilt.KV: -1.1840597027584188
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.08498984406865694
      S00100.iliopsoas.C0: 0.9618910791487372
      S00100.glut_max.C0: -0.17122340268587988
      S11000.iliopsoas.KL: 0.8981069835008585
      S11000.iliopsoas.L0: 1.1438826006564922
      S11000.iliopsoas-pelvis_tilt.KP: 0.2480497125414535
      S11000.iliopsoas-pelvis_tilt.KV: 0.40046893164988007
      S11000.iliopsoas-pelvis_tilt.P0: -0.0486185460844603
      S11000.iliopsoas-hamstrings.KL: -0.21819204256680386
      S11000.iliopsoas-hamstrings.L0: 1.832229595132129
      S11000.hamstrings.KF: 0.26001716891596316
      S11000.glut_max.KF: 1.0361195396211722
