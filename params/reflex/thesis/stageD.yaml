# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 12, score 90.0509
# {"fall": 0.0, "speed": 17.9933, "effort": 1.4371, "grf": 13.2374, "knee_limit": 1.2262, "asymmetry": 0.0, "ranges": 12.9242, "stance": 0.0, "strike": 0.0, "total": 90.0509, "fell": 0.0, "perturbed": 24.0702, "perturbed.fell": 0.0, "short_hamstring": 5.7119, "short_hamstring.fell": 0.0, "weak_hamstring": 9.3354, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 4.1152, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 4 --perturb-around all --perturb-fmax 0.2 --perturb-lopt 0.08 --init params/reflex/thesis/stageC.mean.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 7 --nthread 2 --out params/reflex/thesis/stageD.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageC.mean.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.09008453717765624
      hip_flexion_r.offset: 0.012125921061819919
      knee_angle_r.offset: 0.04739118507440145
      ankle_angle_r.offset: 0.1431238152473765
      hip_flexion_l.offset: -0.16002850227933077
      knee_angle_l.offset: 0.05836951757025072
      ankle_angle_l.offset: -0.007778702033155302
      stance_load_threshold: 0.15753931122628947
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4325074969275597
      S11111.tib_ant.L0: 0.5890241884073308
      S11111.tib_ant-soleus.KF: -0.6328571595213662
      S00111.soleus.KF: 1.1115823712303063
      S00111.gastroc.KF: 1.512642815951331
      S00011.vasti.KF: 2.1269876748762635
      S00011.vasti.C0: 0.24313002697050842
      S00011.vasti-knee_angle.pos_max: -0.2981609498709703
      S00011.hamstrings-pelvis_tilt.KP: 2.3556857335314167
      S00011.hamstrings-pelvis_tilt.KV: 0.5829345359701184
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.019147122051794238
      S00011.glut_max-pelvis_tilt.KP: 3.3843132544607823
      S00011.glut_max-pelvis_tilt.KV: 0.6237037395616467
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.024786133274036767
      S00011.iliopsoas-pelvis_tilt.KP: -2.3876650713093346
      S00011.iliopsoas-pelvis_tilt.KV: -0.3908571137713812
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.26772658012837164
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.01701631955065655
      S11000.iliopsoas.KL: 0.7707154945437223
      S11000.iliopsoas.L0: 0.6463884706163616
      S11000.iliopsoas-pelvis_tilt.KP: 0.6267828964296231
      S11000.iliopsoas-pelvis_tilt.KV: 0.10447308229066098
      S11000.iliopsoas-pelvis_tilt.P0: 0.02439390420519244
      S11000.iliopsoas-hamstrings.KL: -0.5601874633203094
      S11000.iliopsoas-hamstrings.L0: 1.102304816143634
      S11000.hamstrings.KF: 0.09798589344580803
      S11000.glut_max.KF: 0.42940790787344063
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
