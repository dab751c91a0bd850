# CMA-ES distribution mean after generation 133
# made by: exo-gait optimize-reflex --condition healthy --init docs/optimization/robust/healthy_stage8.yaml --judge nominal --aggregate q75 --popsize 12 --variants 6 --init-noise 0.01 --resample --rel-std 0.03 --delay-jitter 0.001 --push 3 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=1000 --weight speed=1000 --weight fall=1000 --weight strike_sink=400 --weight strike_knee=4 --generations 300 --seed 37 --out runs/reflex/robust/c1.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from docs/optimization/robust/healthy_stage8.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.08487709047342262
      hip_flexion_r.offset: 0.06413818392042805
      knee_angle_r.offset: 0.01999616457726084
      ankle_angle_r.offset: 0.06742376946950807
      hip_flexion_l.offset: 0.0593400386434804
      knee_angle_l.offset: 0.08244006782284216
      ankle_angle_l.offset: 0.09809034264657487
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 1.1778782245597026
      S11111.tib_ant.L0: 0.5350390988964449
      S11111.tib_ant-soleus.KF: 0.1085285965463578
      S00111.soleus.KF: 2.4372839892770743
      S00111.gastroc.KF: 5.917759201915657
      S00011.vasti.KF: 0.292742529202622
      S00011.vasti.C0: 0.39520490948781506
      S00011.vasti-knee_angle.pos_max: -0.3412978222721665
      S00011.hamstrings-pelvis_tilt.KP: 1.6280956029715778
      S00011.hamstrings-pelvis_tilt.KV: 0.03314094731930865
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.011736461561314561
      S00011.glut_max-pelvis_tilt.KP: 2.4055675452840637
      S00011.glut_max-pelvis_tilt.KV: 0.2607016708626891
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.07795992085576094
      S00011.iliopsoas-pelvis_tilt.KP: -4.99600770102847
      S00011.iliopsoas-pelvis_tilt.KV: -1.7899679495200231
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.008515382896882057
      S00100.iliopsoas.C0: 0.6770251417249179
      S00100.glut_max.C0: -0.19343528970874455
      S11000.iliopsoas.KL: 0.638785059300033
      S11000.iliopsoas.L0: 2.0
      S11000.iliopsoas-pelvis_tilt.KP: 0.15287565378251913
      S11000.iliopsoas-pelvis_tilt.KV: 0.2235494987476755
      S11000.iliopsoas-pelvis_tilt.P0: -0.036972340980499965
      S11000.iliopsoas-hamstrings.KL: -0.19203573037515
      S11000.iliopsoas-hamstrings.L0: 1.484665134208042
      S11000.hamstrings.KF: 0.19525952545345673
      S11000.glut_max.KF: 1.1856553044265408
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
