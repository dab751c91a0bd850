# exo_gait reflex parameters for condition 'short_hamstring@0.86', CMA-ES generation 35, score 1.2818
# {"fall": 0.0, "speed": 0.0, "effort": 1.064, "grf": 0.1755, "knee_limit": 0.0138, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "stride": 0.0, "total": 1.2533, "fell": 0.0, "proximity": 0.0285}
# made by: exo-gait optimize-reflex --condition short_hamstring@0.86 --objective patient --init params/reflex/thesis/own/short_hamstring@0.86.init.yaml --proximity 1 --variants 4 --resample --popsize 12 --rel-std 0.02 --generations 40 --duration 10 --seed 1 --nthread 1 --out params/reflex/thesis/own/short_hamstring@0.86.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/own/short_hamstring@0.86.init.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.06410746302939652
      hip_flexion_r.offset: -0.017738416193705843
      knee_angle_r.offset: -0.002765291328316411
      ankle_angle_r.offset: 0.11832995401444868
      hip_flexion_l.offset: -0.10732386232256835
      knee_angle_l.offset: -0.02666899527381693
      ankle_angle_l.offset: -0.07393173080864927
      stance_load_threshold: 0.164683128579073
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.5277046755825743
      S11111.tib_ant.L0: 0.555499092651622
      S11111.tib_ant-soleus.KF: -0.6288546302742771
      S00111.soleus.KF: 1.255727573957636
      S00111.gastroc.KF: 1.4126999013261856
      S00011.vasti.KF: 1.8493400761911603
      S00011.vasti.C0: 0.2717370763961755
      S00011.vasti-knee_angle.pos_max: -0.3074994873135443
      S00011.hamstrings-pelvis_tilt.KP: 2.5558946551079313
      S00011.hamstrings-pelvis_tilt.KV: 0.7061873520518159
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.0023855129165942755
      S00011.glut_max-pelvis_tilt.KP: 4.611365115737645
      S00011.glut_max-pelvis_tilt.KV: 0.8315671534187373
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.032181705013514174
      S00011.iliopsoas-pelvis_tilt.KP: -2.4476635529331214
      S00011.iliopsoas-pelvis_tilt.KV: -0.4482953770290524
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.3547626792540219
      S00100.iliopsoas.C0: 0.8358275292237654
      S00100.glut_max.C0: -0.03398099724317822
      S11000.iliopsoas.KL: 0.8283209057910902
      S11000.iliopsoas.L0: 0.5923562985668118
      S11000.iliopsoas-pelvis_tilt.KP: 0.7715270151579396
      S11000.iliopsoas-pelvis_tilt.KV: 0.1640458908900017
      S11000.iliopsoas-pelvis_tilt.P0: 0.026010252472365353
      S11000.iliopsoas-hamstrings.KL: -0.5322268015523396
      S11000.iliopsoas-hamstrings.L0: 1.0701716971859634
      S11000.hamstrings.KF: 0.11906570014937437
      S11000.glut_max.KF: 0.520695000106839
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
