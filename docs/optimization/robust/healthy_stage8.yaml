# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 17, score 18.3300
# {"fall": 0.0, "speed": 0.0, "effort": 1.7197, "grf": 15.7525, "knee_limit": 0.381, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.4767, "total": 18.33}
# made by: exo-gait optimize-reflex --condition healthy --init runs/reflex/healthy_stage5.yaml --generations 20 --popsize 12 --seed 8 --duration 30 --variants 3 --rel-std 0.01 --weight grf=60 --weight grf_excess=300 --weight grf_max=1.35 --out runs/reflex/healthy8.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/healthy_stage5.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.09219590815930091
      hip_flexion_r.offset: 0.025640111378210775
      knee_angle_r.offset: 0.03837930877469886
      ankle_angle_r.offset: 0.013673932661376464
      hip_flexion_l.offset: 0.07993844083003206
      knee_angle_l.offset: 0.09377944311535019
      ankle_angle_l.offset: 0.10599263842820564
      stance_load_threshold: 0.011983685604994004
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.9045929934715609
      S11111.tib_ant.L0: 0.49532776089187847
      S11111.tib_ant-soleus.KF: 0.12982706778320063
      S00111.soleus.KF: 2.376562450941678
      S00111.gastroc.KF: 6.786936793246653
      S00011.vasti.KF: 0.2580460975597992
      S00011.vasti.C0: 0.3775112881673856
      S00011.vasti-knee_angle.pos_max: -0.3867037215894169
      S00011.hamstrings-pelvis_tilt.KP: 1.5100180592307564
      S00011.hamstrings-pelvis_tilt.KV: 0.12842025585995834
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.04962644917933812
      S00011.glut_max-pelvis_tilt.KP: 3.0663964451790426
      S00011.glut_max-pelvis_tilt.KV: 0.2562466383570781
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.02416991116488832
      S00011.iliopsoas-pelvis_tilt.KP: -5.103358756518092
      S00011.iliopsoas-pelvis_tilt.KV: -1.6802946083952204
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.08419512762433769
      S00100.iliopsoas.C0: 0.669155709654006
      S00100.glut_max.C0: -0.18641645529952824
      S11000.iliopsoas.KL: 0.8554646490615649
      S11000.iliopsoas.L0: 1.9216614459702754
      S11000.iliopsoas-pelvis_tilt.KP: 0.2278142939432851
      S11000.iliopsoas-pelvis_tilt.KV: 0.22164314201060842
      S11000.iliopsoas-pelvis_tilt.P0: -0.047133495634950305
      S11000.iliopsoas-hamstrings.KL: -0.153361982754912
      S11000.iliopsoas-hamstrings.L0: 1.4051132473354602
      S11000.hamstrings.KF: 0.18910477323683123
      S11000.glut_max.KF: 1.1623895957565842
