# exo_gait reflex parameters for condition 'healthy': the robust healthy gait (gait issue).
# CMA-ES distribution mean of robust stage r4 after generation 41; each candidate of stages r1-r4
# was scored on 9-12 perturbed walks at once (initial-state noise 0.03-0.035 rad, ±2 ms delay
# jitter, ±10 N·s pelvis pushes) by their 75th percentile. The chain (docs/notebook/gaits.md, files in
# docs/optimization/robust/):
#   r1: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_stage8.yaml --generations 30 --popsize 16 --seed 21 --duration 10 --variants 9 --init-noise 0.03 --delay-jitter 0.002 --push 10 --aggregate q75 --rel-std 0.05 --out runs/reflex/robust/r1.yaml
#   r2: ... --init docs/optimization/robust/healthy_r1.yaml --generations 40 --popsize 16 --seed 22 --duration 8 --variants 12 --init-noise 0.035 --delay-jitter 0.002 --push 10 --aggregate q75 --resample --rel-std 0.03 --out runs/reflex/robust/r2.yaml  (stopped after 25; its mean: healthy_r2_mean.yaml)
#   r3: ... --init docs/optimization/robust/healthy_r2_mean.yaml --generations 40 --popsize 16 --seed 23 (as r2) --weight grf=40 --weight grf_excess=200 --weight speed=200 --out runs/reflex/robust/r3.yaml  (stopped after 21; its mean: healthy_r3_mean.yaml)
#   r4: ... --init docs/optimization/robust/healthy_r3_mean.yaml --generations 80 --popsize 16 --seed 24 (as r2) --weight grf=80 --weight grf_excess=300 --weight grf_max=1.35 --weight speed=200 --out runs/reflex/robust/r4.yaml  (stopped after 49; this file: runs/reflex/robust/r4.mean.yaml after 41)
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/robust/r3.final_mean.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: 0.05748876113259051
      hip_flexion_r.offset: -0.043754181088325905
      knee_angle_r.offset: -0.03686131505213175
      ankle_angle_r.offset: -0.0004745198035608078
      hip_flexion_l.offset: 0.1069236386376214
      knee_angle_l.offset: 0.024293891052197286
      ankle_angle_l.offset: 0.059401019209051345
      stance_load_threshold: 0.01830991164087082
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.960691721758942
      S11111.tib_ant.L0: 0.4516367958496561
      S11111.tib_ant-soleus.KF: 0.1941940848026174
      S00111.soleus.KF: 2.2406659453261737
      S00111.gastroc.KF: 7.670220103957263
      S00011.vasti.KF: 0.280856482572839
      S00011.vasti.C0: 0.4523949398889954
      S00011.vasti-knee_angle.pos_max: -0.2854034042588523
      S00011.hamstrings-pelvis_tilt.KP: 1.7123748126444633
      S00011.hamstrings-pelvis_tilt.KV: 0.1551037687431804
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.03982951104301541
      S00011.glut_max-pelvis_tilt.KP: 2.166053932347382
      S00011.glut_max-pelvis_tilt.KV: 0.3012269163783396
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.06062954247625649
      S00011.iliopsoas-pelvis_tilt.KP: -4.7294347526792935
      S00011.iliopsoas-pelvis_tilt.KV: -1.7427774837533574
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.11152814374238985
      S00100.iliopsoas.C0: 0.9334493532571442
      S00100.glut_max.C0: -0.18952160593416287
      S11000.iliopsoas.KL: 0.5712875126839798
      S11000.iliopsoas.L0: 1.95957688769059
      S11000.iliopsoas-pelvis_tilt.KP: 0.228908007289175
      S11000.iliopsoas-pelvis_tilt.KV: 0.17944471223757313
      S11000.iliopsoas-pelvis_tilt.P0: 0.02973611939202451
      S11000.iliopsoas-hamstrings.KL: -0.15574974303867214
      S11000.iliopsoas-hamstrings.L0: 1.0406095014442696
      S11000.hamstrings.KF: 0.10805411429913103
      S11000.glut_max.KF: 0.999694016006248
