# exo_gait reflex parameters for condition 'weak_hamstring_0.4', CMA-ES generation 19, score 3.0612
# {"fall": 0.0, "speed": 0.0, "effort": 2.1064, "grf": 0.6817, "knee_limit": 0.2732, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "total": 3.0612}
# made by: exo-gait optimize-reflex --condition weak_hamstring_0.4 --objective patient --init runs/reflex/patients/weak_hamstring_0.4.search.yaml --generations 20 --popsize 16 --seed 2 --duration 20 --variants 2 --rel-std 0.05 --nthread 1 --out runs/reflex/patients/weak_hamstring_0.4.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/patients/weak_hamstring_0.4.search.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.07727318064542038
      hip_flexion_r.offset: -0.003327286468313498
      knee_angle_r.offset: 0.020526570156115285
      ankle_angle_r.offset: -0.010370571951449789
      hip_flexion_l.offset: 0.1042638297738616
      knee_angle_l.offset: 0.13472238301379513
      ankle_angle_l.offset: 0.11455779502289426
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 1.3250949726894992
      S11111.tib_ant.L0: 0.4282887077246833
      S11111.tib_ant-soleus.KF: 0.004445088654197804
      S00111.soleus.KF: 1.8233435442031956
      S00111.gastroc.KF: 5.051612052497129
      S00011.vasti.KF: 0.4818248519965913
      S00011.vasti.C0: 0.3570692658000062
      S00011.vasti-knee_angle.pos_max: -0.37251907541351836
      S00011.hamstrings-pelvis_tilt.KP: 3.302768835125981
      S00011.hamstrings-pelvis_tilt.KV: 0.20477012482426638
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.022409784094742775
      S00011.glut_max-pelvis_tilt.KP: 4.595516382217772
      S00011.glut_max-pelvis_tilt.KV: 0.3821337200738966
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.00895201434463453
      S00011.iliopsoas-pelvis_tilt.KP: -4.752743812084554
      S00011.iliopsoas-pelvis_tilt.KV: -1.6225209760272634
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.09633653944912383
      S00100.iliopsoas.C0: 0.43120904643058433
      S00100.glut_max.C0: -0.2838954246373365
      S11000.iliopsoas.KL: 0.3500794726385582
      S11000.iliopsoas.L0: 1.6147803136725554
      S11000.iliopsoas-pelvis_tilt.KP: 0.11913377713475383
      S11000.iliopsoas-pelvis_tilt.KV: 0.40581075721133897
      S11000.iliopsoas-pelvis_tilt.P0: 0.007922070132069981
      S11000.iliopsoas-hamstrings.KL: -0.022626337644075692
      S11000.iliopsoas-hamstrings.L0: 1.9405928120807412
      S11000.hamstrings.KF: 0.11041209137497429
      S11000.glut_max.KF: 0.41946126755803803
