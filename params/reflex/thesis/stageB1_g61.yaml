# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 61, score 106.4347
# {"fall": 0.0, "speed": 0.0, "effort": 1.0184, "grf": 1.4637, "knee_limit": 1.4187, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "total": 106.4347, "fell": 0.0, "short_hamstring": 7.7487, "short_hamstring.fell": 0.0, "weak_iliopsoas": 4.2471, "weak_iliopsoas.fell": 0.0, "hamstrings.fmax=0.6": 6.4649, "hamstrings.fmax=0.6.fell": 0.0, "weak_hamstring": 84.0731, "weak_hamstring.fell": 1.0}
# made by: exo-gait optimize-reflex --condition healthy --objective patient --model short_hamstring --model weak_iliopsoas --model hamstrings.fmax=0.6 --model weak_hamstring --init params/reflex/thesis/stageA.yaml --popsize 24 --variants 1 --rel-std 0.1 --generations 300 --duration 10 --seed 5 --nthread 2 --out params/reflex/thesis/stageB1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageA.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07023669602141351
      hip_flexion_r.offset: 0.03462040707381051
      knee_angle_r.offset: 0.04658362377904387
      ankle_angle_r.offset: 0.1548882291429658
      hip_flexion_l.offset: -0.07913357576001451
      knee_angle_l.offset: 0.06739069711385949
      ankle_angle_l.offset: -0.017589710946679687
      stance_load_threshold: 0.11922822968442376
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.43081520841927456
      S11111.tib_ant.L0: 0.5789128900731285
      S11111.tib_ant-soleus.KF: -0.6425914445650636
      S00111.soleus.KF: 1.1252287971388277
      S00111.gastroc.KF: 1.5968089870732947
      S00011.vasti.KF: 2.37408182598083
      S00011.vasti.C0: 0.17446825414088857
      S00011.vasti-knee_angle.pos_max: -0.2214528333620937
      S00011.hamstrings-pelvis_tilt.KP: 1.5621469941440698
      S00011.hamstrings-pelvis_tilt.KV: 0.4629299232680793
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.07844634145040283
      S00011.glut_max-pelvis_tilt.KP: 2.6289973460669507
      S00011.glut_max-pelvis_tilt.KV: 0.8483135463075946
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.0018271420775754707
      S00011.iliopsoas-pelvis_tilt.KP: -2.476247172122023
      S00011.iliopsoas-pelvis_tilt.KV: -0.6194583925613604
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.17684744769144167
      S00100.iliopsoas.C0: 0.7003372873922694
      S00100.glut_max.C0: 0.029864142305823745
      S11000.iliopsoas.KL: 0.5417149525712989
      S11000.iliopsoas.L0: 0.6501710130373334
      S11000.iliopsoas-pelvis_tilt.KP: 1.5200531540742932
      S11000.iliopsoas-pelvis_tilt.KV: 0.1072446389464638
      S11000.iliopsoas-pelvis_tilt.P0: 0.04382950186471894
      S11000.iliopsoas-hamstrings.KL: -0.7433189641381327
      S11000.iliopsoas-hamstrings.L0: 0.7967033188899039
      S11000.hamstrings.KF: 0.15018484814427213
      S11000.glut_max.KF: 0.2762425656862786
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
