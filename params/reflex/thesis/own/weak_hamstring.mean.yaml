# CMA-ES distribution mean after generation 60
# made by: exo-gait optimize-reflex --condition weak_hamstring --objective patient --init params/reflex/thesis/stageB1_g61.yaml --proximity 1 --popsize 16 --variants 1 --rel-std 0.1 --generations 60 --duration 10 --seed 3 --nthread 1 --out params/reflex/thesis/own/weak_hamstring.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageB1_g61.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.07929770044978765
      hip_flexion_r.offset: 0.064303950232785
      knee_angle_r.offset: 0.06898251511735391
      ankle_angle_r.offset: 0.06886167684356027
      hip_flexion_l.offset: -0.07440988506870698
      knee_angle_l.offset: 0.12069291278854169
      ankle_angle_l.offset: -0.00164242585100359
      stance_load_threshold: 0.12601773826868787
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.37623493061986907
      S11111.tib_ant.L0: 0.46488176217971044
      S11111.tib_ant-soleus.KF: -0.7812335965408796
      S00111.soleus.KF: 0.04573613882342009
      S00111.gastroc.KF: 1.6615191262883346
      S00011.vasti.KF: 2.063244842120807
      S00011.vasti.C0: 0.07880986984149943
      S00011.vasti-knee_angle.pos_max: -0.13892369939495572
      S00011.hamstrings-pelvis_tilt.KP: 2.3059196877457686
      S00011.hamstrings-pelvis_tilt.KV: 0.675990099747402
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.1117936380597822
      S00011.glut_max-pelvis_tilt.KP: 4.027574172388322
      S00011.glut_max-pelvis_tilt.KV: 1.000458272352413
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.029787311292781553
      S00011.iliopsoas-pelvis_tilt.KP: -1.6783297060136815
      S00011.iliopsoas-pelvis_tilt.KV: -0.5748600680854475
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2436575365120136
      S00100.iliopsoas.C0: 0.6163795826613612
      S00100.glut_max.C0: 0.04395775175103386
      S11000.iliopsoas.KL: 0.45490438363913505
      S11000.iliopsoas.L0: 0.5585638629270214
      S11000.iliopsoas-pelvis_tilt.KP: 0.782551590001223
      S11000.iliopsoas-pelvis_tilt.KV: 0.11983586518867226
      S11000.iliopsoas-pelvis_tilt.P0: 0.0005313398523220866
      S11000.iliopsoas-hamstrings.KL: -1.2114532851128839
      S11000.iliopsoas-hamstrings.L0: 0.8023518380319424
      S11000.hamstrings.KF: 0.1813952081069374
      S11000.glut_max.KF: 0.4763044755977943
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
