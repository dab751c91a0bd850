# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 42, score 88.7990
# {"fall": 0.0, "speed": 15.65, "effort": 1.8828, "grf": 37.5258, "knee_limit": 0.5173, "asymmetry": 0.0, "ranges": 2.1927, "stance": 21.8869, "strike": 9.1434, "total": 88.799, "fell": 1.0}
# made by: exo-gait optimize-reflex --condition healthy --init runs/reflex/robust/c1_mean_g41.yaml --judge nominal --aggregate q75 --popsize 12 --variants 6 --init-noise 0.02 --resample --rel-std 0.03 --delay-jitter 0.002 --push 6 --duration 12 --weight grf=150 --weight grf_excess=500 --weight grf_max=1.4 --weight stance=1000 --weight speed=1000 --weight fall=1000 --weight strike_sink=400 --weight strike_knee=4 --generations 300 --seed 38 --out runs/reflex/robust/c2.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/robust/c1_mean_g41.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.04398648007900661
      hip_flexion_r.offset: -0.026944676504155156
      knee_angle_r.offset: 0.08007065694011185
      ankle_angle_r.offset: 0.034161585537363814
      hip_flexion_l.offset: 0.04812424454899667
      knee_angle_l.offset: 0.14099372539723873
      ankle_angle_l.offset: 0.10500450775282738
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 1.148856923948454
      S11111.tib_ant.L0: 0.4943314515564213
      S11111.tib_ant-soleus.KF: 0.1585657886616923
      S00111.soleus.KF: 2.0726572539235097
      S00111.gastroc.KF: 6.744511321811293
      S00011.vasti.KF: 0.2639487369449279
      S00011.vasti.C0: 0.42595166032158227
      S00011.vasti-knee_angle.pos_max: -0.36897561127399625
      S00011.hamstrings-pelvis_tilt.KP: 1.722651367238467
      S00011.hamstrings-pelvis_tilt.KV: 0.11966093518482007
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.07346278185710364
      S00011.glut_max-pelvis_tilt.KP: 2.9793493163601434
      S00011.glut_max-pelvis_tilt.KV: 0.23298591936301544
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.04255272627709068
      S00011.iliopsoas-pelvis_tilt.KP: -5.127528149779547
      S00011.iliopsoas-pelvis_tilt.KV: -1.6348742491999624
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.08562828798147973
      S00100.iliopsoas.C0: 0.7527674254029053
      S00100.glut_max.C0: -0.16553442732724288
      S11000.iliopsoas.KL: 0.8645713581380179
      S11000.iliopsoas.L0: 2.0
      S11000.iliopsoas-pelvis_tilt.KP: 0.217071830964638
      S11000.iliopsoas-pelvis_tilt.KV: 0.1957780220612629
      S11000.iliopsoas-pelvis_tilt.P0: -0.05979185280276818
      S11000.iliopsoas-hamstrings.KL: -0.16385019490648106
      S11000.iliopsoas-hamstrings.L0: 1.4815528667249747
      S11000.hamstrings.KF: 0.21364497606433203
      S11000.glut_max.KF: 1.1385164091243547
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
