# SCONE's optimized GH2010v8 parameters for H0914 under Hyfydy (best column of
# reference/scone-h0914/ResultH0914Gait10.par), SCONE names. A start point, not an answer.
# ROS sees each entry as the parameter gains.<name>. Names absent here take GH2010's defaults.
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: ResultH0914Gait10.par
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: 0.026859544
      hip_flexion_r.offset: 0.038808091
      knee_angle_r.offset: 0.048781844
      ankle_angle_r.offset: 0.0098750067
      hip_flexion_l.offset: -0.033413902
      knee_angle_l.offset: 0.037430445
      ankle_angle_l.offset: 0.028693397
      stance_load_threshold: 0.10860387
      S11111.tib_ant.KL: 1.1884167
      S11111.tib_ant.L0: 0.71468405
      S11111.tib_ant-soleus.KF: 0.048289623
      S00111.soleus.KF: 1.475558
      S00111.gastroc.KF: 2.4698749
      S00011.vasti.KF: 1.1097738
      S00011.vasti.C0: 0.18101517
      S00011.vasti-knee_angle.pos_max: -0.34062226
      S00011.hamstrings-pelvis_tilt.KP: 1.2568806
      S00011.hamstrings-pelvis_tilt.KV: 0.25633516
      S00011.hamstrings-pelvis_tilt.C0: 0.029079882
      S00011.glut_max-pelvis_tilt.KP: 1.4025267
      S00011.glut_max-pelvis_tilt.KV: 0.28233216
      S00011.glut_max-pelvis_tilt.C0: -0.022210548
      S00011.iliopsoas-pelvis_tilt.KP: -2.8804074
      S00011.iliopsoas-pelvis_tilt.KV: -0.56639049
      S00011.iliopsoas-pelvis_tilt.C0: 0.10459077
      S00100.iliopsoas.C0: 0.39801588
      S00100.glut_max.C0: -0.21828756
      S11000.iliopsoas.KL: 0.79948169
      S11000.iliopsoas.L0: 0.80227692
      S11000.iliopsoas-pelvis_tilt.P0: -0.017261001
      S11000.iliopsoas-pelvis_tilt.KP: 0.93440113
      S11000.iliopsoas-pelvis_tilt.KV: 0.14918786
      S11000.iliopsoas-hamstrings.KL: -0.13185013
      S11000.iliopsoas-hamstrings.L0: 0.79819188
      S11000.hamstrings.KF: 0.17888356
      S11000.glut_max.KF: 0.61460848
