# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 5, score 75.3779
# {"fall": 0.0, "speed": 27.2526, "effort": 1.1141, "grf": 6.2365, "knee_limit": 1.2751, "asymmetry": 0.0, "ranges": 9.1729, "stance": 0.0, "strike": 0.0, "total": 75.3779, "fell": 0.0, "perturbed": 10.1027, "perturbed.fell": 0.0, "short_hamstring": 7.729, "short_hamstring.fell": 0.0, "weak_hamstring": 8.4713, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 4.0238, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 3 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/stageC.mean.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 8 --nthread 2 --out params/reflex/thesis/stageE.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageC.mean.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.1036867955413355
      hip_flexion_r.offset: 0.03975182439817989
      knee_angle_r.offset: -0.009451569402849854
      ankle_angle_r.offset: 0.12578505438299573
      hip_flexion_l.offset: -0.14821283067375476
      knee_angle_l.offset: 0.02261627202094088
      ankle_angle_l.offset: -0.01139113088550805
      stance_load_threshold: 0.15823002185553547
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.432655771122076
      S11111.tib_ant.L0: 0.6021560459135014
      S11111.tib_ant-soleus.KF: -0.7253217536088772
      S00111.soleus.KF: 1.0692834920149754
      S00111.gastroc.KF: 1.5283464632703192
      S00011.vasti.KF: 2.198591474297074
      S00011.vasti.C0: 0.25061929146550954
      S00011.vasti-knee_angle.pos_max: -0.3090155379698858
      S00011.hamstrings-pelvis_tilt.KP: 2.1186694722047843
      S00011.hamstrings-pelvis_tilt.KV: 0.6636296791515991
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.03106272051807421
      S00011.glut_max-pelvis_tilt.KP: 3.8045842291717817
      S00011.glut_max-pelvis_tilt.KV: 0.6289039794860368
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.019036146340280044
      S00011.iliopsoas-pelvis_tilt.KP: -2.4702827688307556
      S00011.iliopsoas-pelvis_tilt.KV: -0.3891295294482257
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.28283710101868215
      S00100.iliopsoas.C0: 0.941771023141225
      S00100.glut_max.C0: -0.032367310347765674
      S11000.iliopsoas.KL: 0.7326387889962881
      S11000.iliopsoas.L0: 0.7618130593252476
      S11000.iliopsoas-pelvis_tilt.KP: 0.6841634935438835
      S11000.iliopsoas-pelvis_tilt.KV: 0.11219684360000196
      S11000.iliopsoas-pelvis_tilt.P0: 0.04007320544470319
      S11000.iliopsoas-hamstrings.KL: -0.5298193703617105
      S11000.iliopsoas-hamstrings.L0: 1.0892877020762848
      S11000.hamstrings.KF: 0.0954877487150497
      S11000.glut_max.KF: 0.3951279217527661
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
