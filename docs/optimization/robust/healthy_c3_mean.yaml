# CMA-ES distribution mean after generation 207
# made by: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_c2_mean.yaml --judge nominal --aggregate q75 --popsize 12 --variants 6 --init-noise 0.03 --resample --rel-std 0.03 --delay-jitter 0.002 --push 10 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=1000 --weight speed=1000 --weight fall=1000 --weight strike_sink=400 --weight strike_knee=4 --generations 300 --seed 39 --out runs/reflex/robust/c3.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from docs/optimization/robust/healthy_c2_mean.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.022228463849134798
      hip_flexion_r.offset: -0.08761407319987152
      knee_angle_r.offset: 0.12906115422510003
      ankle_angle_r.offset: 0.01428068066625991
      hip_flexion_l.offset: 0.03140935235488968
      knee_angle_l.offset: 0.19194248925476304
      ankle_angle_l.offset: 0.08091127749907509
      stance_load_threshold: 0.017519682997973504
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.9350418649135753
      S11111.tib_ant.L0: 0.4918111594718973
      S11111.tib_ant-soleus.KF: 0.11445967708638868
      S00111.soleus.KF: 2.040317072092544
      S00111.gastroc.KF: 4.9242122249168165
      S00011.vasti.KF: 0.22282365647196875
      S00011.vasti.C0: 0.46615771025922886
      S00011.vasti-knee_angle.pos_max: -0.35945709179225405
      S00011.hamstrings-pelvis_tilt.KP: 2.3355424140127115
      S00011.hamstrings-pelvis_tilt.KV: 0.08519571342894272
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.010868629508934795
      S00011.glut_max-pelvis_tilt.KP: 2.0787585367317027
      S00011.glut_max-pelvis_tilt.KV: 0.08512202145779957
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.030691614654125867
      S00011.iliopsoas-pelvis_tilt.KP: -5.381434335062393
      S00011.iliopsoas-pelvis_tilt.KV: -1.4172422824108186
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.14059403118637842
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.02419312539541897
      S11000.iliopsoas.KL: 0.7629536963742357
      S11000.iliopsoas.L0: 1.5779271085093556
      S11000.iliopsoas-pelvis_tilt.KP: 0.2511718286570111
      S11000.iliopsoas-pelvis_tilt.KV: 0.1884197577123799
      S11000.iliopsoas-pelvis_tilt.P0: -0.027898233235409846
      S11000.iliopsoas-hamstrings.KL: -0.13109789408874004
      S11000.iliopsoas-hamstrings.L0: 2.0
      S11000.hamstrings.KF: 0.07880328720906873
      S11000.glut_max.KF: 1.3097848839569288
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
