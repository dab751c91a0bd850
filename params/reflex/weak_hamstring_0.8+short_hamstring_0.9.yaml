# exo_gait reflex parameters for condition 'weak_hamstring_0.8+short_hamstring_0.9', CMA-ES generation 19, score 1.8276
# {"fall": 0.0, "speed": 0.0, "effort": 1.4802, "grf": 0.0, "knee_limit": 0.3475, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "total": 1.8276}
# made by: exo-gait optimize-reflex --condition weak_hamstring_0.8+short_hamstring_0.9 --objective patient --init runs/reflex/patients/weak_hamstring_0.8+short_hamstring_0.9.search.yaml --generations 20 --popsize 16 --seed 2 --duration 20 --variants 2 --rel-std 0.05 --nthread 1 --out runs/reflex/patients/weak_hamstring_0.8+short_hamstring_0.9.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from runs/reflex/patients/weak_hamstring_0.8+short_hamstring_0.9.search.yaml
    gains:
      initial_load: 0.37920002
      pelvis_tilt.offset: -0.07809299082649021
      hip_flexion_r.offset: 0.018660323621044684
      knee_angle_r.offset: 0.03187603879941184
      ankle_angle_r.offset: -0.029364696603941094
      hip_flexion_l.offset: 0.10525435061348494
      knee_angle_l.offset: 0.07102746414530356
      ankle_angle_l.offset: 0.1383943595763214
      stance_load_threshold: 0.001
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      S11111.tib_ant.KL: 0.7310315471771192
      S11111.tib_ant.L0: 0.623798684220048
      S11111.tib_ant-soleus.KF: 0.11367528515926431
      S00111.soleus.KF: 1.8188262566842668
      S00111.gastroc.KF: 10.0
      S00011.vasti.KF: 0.3613611733366479
      S00011.vasti.C0: 0.33280631484150247
      S00011.vasti-knee_angle.pos_max: -0.49924556910093637
      S00011.hamstrings-pelvis_tilt.KP: 2.2160110390021415
      S00011.hamstrings-pelvis_tilt.KV: 0.18202147863750756
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.01619484324375081
      S00011.glut_max-pelvis_tilt.KP: 6.170978755981814
      S00011.glut_max-pelvis_tilt.KV: 0.21008574014485437
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.026725313269420656
      S00011.iliopsoas-pelvis_tilt.KP: -4.538735591900982
      S00011.iliopsoas-pelvis_tilt.KV: -0.6979194660986574
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.0052116105908334084
      S00100.iliopsoas.C0: 0.44200999397018814
      S00100.glut_max.C0: -0.1315556255476143
      S11000.iliopsoas.KL: 0.7217615124641416
      S11000.iliopsoas.L0: 1.8220650216353742
      S11000.iliopsoas-pelvis_tilt.KP: 0.40662118901222766
      S11000.iliopsoas-pelvis_tilt.KV: 0.2228141661840105
      S11000.iliopsoas-pelvis_tilt.P0: -0.06682207691643023
      S11000.iliopsoas-hamstrings.KL: -0.19185411264154054
      S11000.iliopsoas-hamstrings.L0: 0.9346404595295559
      S11000.hamstrings.KF: 0.1445417227492054
      S11000.glut_max.KF: 0.67989447397436
