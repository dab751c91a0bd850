# short_hamstring@0.86's gains as the body of record interpolates them (exo_gait.control.reflex_params.severity_sets):
# 0.7 × params/reflex/thesis_sets/short_hamstring.yaml + 0.3 × params/reflex/thesis_sets/healthy.yaml; the --init of own/short_hamstring@0.86.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: "interpolated: 0.7 \xD7 params/reflex/thesis_sets/short_hamstring.yaml + 0.3 \xD7 params/reflex/thesis_sets/healthy.yaml"
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08019429849072254
      hip_flexion_r.offset: -0.005361982050504869
      knee_angle_r.offset: -0.0008452739937271966
      ankle_angle_r.offset: 0.13924986275478646
      hip_flexion_l.offset: -0.10565808896351596
      knee_angle_l.offset: -0.01975127897122414
      ankle_angle_l.offset: -0.05258119434590223
      stance_load_threshold: 0.15884748144757874
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.5058350681221231
      S11111.tib_ant.L0: 0.5845346386661856
      S11111.tib_ant-soleus.KF: -0.6223795497766681
      S00111.soleus.KF: 1.2297413199766527
      S00111.gastroc.KF: 1.3719085889550289
      S00011.vasti.KF: 2.0109399581338097
      S00011.vasti.C0: 0.2479978561882027
      S00011.vasti-knee_angle.pos_max: -0.29474559268799283
      S00011.hamstrings-pelvis_tilt.KP: 2.2256665317608193
      S00011.hamstrings-pelvis_tilt.KV: 0.6923872590497558
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: 0.013816844309403855
      S00011.glut_max-pelvis_tilt.KP: 4.94370353239108
      S00011.glut_max-pelvis_tilt.KV: 0.746824440675163
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.007177305107889864
      S00011.iliopsoas-pelvis_tilt.KP: -2.722315701506307
      S00011.iliopsoas-pelvis_tilt.KV: -0.3944880961639795
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2899348857132
      S00100.iliopsoas.C0: 0.8573023312543203
      S00100.glut_max.C0: -0.047773253468629304
      S11000.iliopsoas.KL: 0.8050681532109576
      S11000.iliopsoas.L0: 0.5978125495583251
      S11000.iliopsoas-pelvis_tilt.KP: 0.8466678072074777
      S11000.iliopsoas-pelvis_tilt.KV: 0.1531534882212417
      S11000.iliopsoas-pelvis_tilt.P0: 0.013143672891220969
      S11000.iliopsoas-hamstrings.KL: -0.507169164491461
      S11000.iliopsoas-hamstrings.L0: 1.0185997258980455
      S11000.hamstrings.KF: 0.09782974825573314
      S11000.glut_max.KF: 0.5792394110626193
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
