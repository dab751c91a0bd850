# CMA-ES distribution mean after generation 21
# made by: exo-gait optimize-reflex --condition weak_hamstring --objective patient --init params/reflex/weak_hamstring.yaml --proximity 3 --proximity-to params/reflex/healthy.yaml --generations 40 --popsize 12 --seed 3 --duration 8 --variants 9 --init-noise 0.025 --delay-jitter 0.002 --push 5 --aggregate q75 --resample --rel-std 0.05 --nthread 1 --out runs/reflex/patients_r/weak_hamstring.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/weak_hamstring.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: 0.06535535460926886
      hip_flexion_r.offset: -0.003390423665865243
      knee_angle_r.offset: 0.0014668701359924277
      ankle_angle_r.offset: -0.007015842026157362
      hip_flexion_l.offset: 0.16581392702377495
      knee_angle_l.offset: 0.05761592219834584
      ankle_angle_l.offset: 0.000622951809565897
      stance_load_threshold: 0.0484507417332318
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.806268571797482
      S11111.tib_ant.L0: 0.0
      S11111.tib_ant-soleus.KF: 0.10157046761735117
      S00111.soleus.KF: 1.5535117089125245
      S00111.gastroc.KF: 2.935534136180957
      S00011.vasti.KF: 0.4130500609344699
      S00011.vasti.C0: 0.47805363193400036
      S00011.vasti-knee_angle.pos_max: -0.5248805101405631
      S00011.hamstrings-pelvis_tilt.KP: 4.147797845319208
      S00011.hamstrings-pelvis_tilt.KV: 0.040164800967366104
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.014956777983470587
      S00011.glut_max-pelvis_tilt.KP: 5.898292501735319
      S00011.glut_max-pelvis_tilt.KV: 0.6138213642771109
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.015223211216295829
      S00011.iliopsoas-pelvis_tilt.KP: -3.8624488167758537
      S00011.iliopsoas-pelvis_tilt.KV: -1.8942784593827826
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: -0.13713718661722063
      S00100.iliopsoas.C0: 0.966272739992684
      S00100.glut_max.C0: -0.08001342126314624
      S11000.iliopsoas.KL: 0.3520870840987234
      S11000.iliopsoas.L0: 1.4125899947287606
      S11000.iliopsoas-pelvis_tilt.KP: -0.265796533562034
      S11000.iliopsoas-pelvis_tilt.KV: 0.09155088781219613
      S11000.iliopsoas-pelvis_tilt.P0: -0.05321323580076953
      S11000.iliopsoas-hamstrings.KL: -0.13725984409426412
      S11000.iliopsoas-hamstrings.L0: 2.0
      S11000.hamstrings.KF: -0.03633561511760416
      S11000.glut_max.KF: 0.511394515597468
