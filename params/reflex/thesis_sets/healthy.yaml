# exo_gait's healthy reflex set for the thesis's setting (params/physics.yaml: thesis, the default physics):
# the CMA-ES mean of stageG after generation 78 (params/reflex/thesis/snapshots/stageG_mean_g78.yaml), copied as it is.
# Every condition walks with it but short_hamstring (its own set beside this file); how it was searched: params/reflex/thesis/README.md and docs/physics.md.
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.09257762340763677
      hip_flexion_r.offset: 0.0012036293328975024
      knee_angle_r.offset: 0.021502400303506905
      ankle_angle_r.offset: 0.14596091605458017
      hip_flexion_l.offset: -0.12516393972686718
      knee_angle_l.offset: 0.0051657975118810755
      ankle_angle_l.offset: -0.013179426456616957
      stance_load_threshold: 0.1369722702152393
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.45991448971321913
      S11111.tib_ant.L0: 0.6528171515338216
      S11111.tib_ant-soleus.KF: -0.6042907727549447
      S00111.soleus.KF: 1.171754379740932
      S00111.gastroc.KF: 1.5261636706727943
      S00011.vasti.KF: 2.0539848510362644
      S00011.vasti.C0: 0.2504982607613991
      S00011.vasti-knee_angle.pos_max: -0.34267331721421246
      S00011.hamstrings-pelvis_tilt.KP: 2.3477277739259415
      S00011.hamstrings-pelvis_tilt.KV: 0.6540937363147666
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.028914543616785172
      S00011.glut_max-pelvis_tilt.KP: 5.200791768566695
      S00011.glut_max-pelvis_tilt.KV: 0.7253621074107979
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.0069267501734814885
      S00011.iliopsoas-pelvis_tilt.KP: -2.6767966311010327
      S00011.iliopsoas-pelvis_tilt.KV: -0.39577446401493044
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.3084725818280408
      S00100.iliopsoas.C0: 0.8846293720840293
      S00100.glut_max.C0: -0.06391126308254841
      S11000.iliopsoas.KL: 0.8801381998786111
      S11000.iliopsoas.L0: 0.6389722610196198
      S11000.iliopsoas-pelvis_tilt.KP: 0.7905330949690124
      S11000.iliopsoas-pelvis_tilt.KV: 0.14725135892918056
      S11000.iliopsoas-pelvis_tilt.P0: -0.002317934839104946
      S11000.iliopsoas-hamstrings.KL: -0.5010813071358133
      S11000.iliopsoas-hamstrings.L0: 1.00609651687734
      S11000.hamstrings.KF: 0.10193226067393664
      S11000.glut_max.KF: 0.5487381838106269
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
