# CMA-ES distribution mean after generation 21
# made by: exo-gait optimize-reflex --condition healthy --init runs/reflex/robust/r2.final_mean.yaml --generations 40 --popsize 16 --seed 23 --duration 8 --variants 12 --init-noise 0.035 --delay-jitter 0.002 --push 10 --aggregate q75 --resample --rel-std 0.03 --weight grf=40 --weight grf_excess=200 --weight speed=200 --out runs/reflex/robust/r3.yaml --json
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/robust/r2.final_mean.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: 0.02361263984818715
      hip_flexion_r.offset: -0.04193770213017344
      knee_angle_r.offset: 0.0160158912523604
      ankle_angle_r.offset: -0.032737834377844985
      hip_flexion_l.offset: 0.1331114776994674
      knee_angle_l.offset: 0.051219519981724325
      ankle_angle_l.offset: 0.037423408826469294
      stance_load_threshold: 0.03273821510456075
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.9203430178924787
      S11111.tib_ant.L0: 0.467331280379662
      S11111.tib_ant-soleus.KF: 0.18143991720846894
      S00111.soleus.KF: 2.3136408696159885
      S00111.gastroc.KF: 7.909158417001322
      S00011.vasti.KF: 0.2668253841304298
      S00011.vasti.C0: 0.42685302521188107
      S00011.vasti-knee_angle.pos_max: -0.33036252115785397
      S00011.hamstrings-pelvis_tilt.KP: 1.4797780537136627
      S00011.hamstrings-pelvis_tilt.KV: 0.17086594927004817
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.024145899109598707
      S00011.glut_max-pelvis_tilt.KP: 2.5682709219021755
      S00011.glut_max-pelvis_tilt.KV: 0.3162859690407417
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.06555640131017582
      S00011.iliopsoas-pelvis_tilt.KP: -4.611185689847125
      S00011.iliopsoas-pelvis_tilt.KV: -1.865409647042802
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.12425549406604136
      S00100.iliopsoas.C0: 0.9140772308401117
      S00100.glut_max.C0: -0.20531908695570242
      S11000.iliopsoas.KL: 0.5969179453091167
      S11000.iliopsoas.L0: 1.9860834652874566
      S11000.iliopsoas-pelvis_tilt.KP: 0.24683917306962563
      S11000.iliopsoas-pelvis_tilt.KV: 0.19244591075432552
      S11000.iliopsoas-pelvis_tilt.P0: -0.044952057173059064
      S11000.iliopsoas-hamstrings.KL: -0.15553609257340179
      S11000.iliopsoas-hamstrings.L0: 1.2809266400892987
      S11000.hamstrings.KF: 0.15203064137284397
      S11000.glut_max.KF: 1.085845957571465
