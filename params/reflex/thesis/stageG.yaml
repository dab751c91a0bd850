# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 69, score 98.7449
# {"fall": 0.0, "speed": 15.5149, "effort": 1.243, "grf": 6.958, "knee_limit": 1.2131, "asymmetry": 0.0, "ranges": 9.6538, "stance": 0.0, "strike": 0.0, "stride": 13.58, "total": 98.7449, "fell": 0.0, "perturbed": 29.1349, "perturbed.fell": 0.0, "short_hamstring": 8.4102, "short_hamstring.fell": 0.0, "weak_hamstring": 9.1859, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 3.8512, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective healthy --weight stride=100 --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 6 --perturb-severity --perturb-fmax 0.1 --perturb-lopt 0.03 --init params/reflex/thesis/snapshots/stageE_mean_g62.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 10 --nthread 2 --out params/reflex/thesis/stageG.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/snapshots/stageE_mean_g62.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08699697868580296
      hip_flexion_r.offset: 0.008180783742222393
      knee_angle_r.offset: 0.009856494893672317
      ankle_angle_r.offset: 0.14481181904531532
      hip_flexion_l.offset: -0.12722336474606044
      knee_angle_l.offset: 0.019272063103310866
      ankle_angle_l.offset: -0.01956585459990465
      stance_load_threshold: 0.1359269366160226
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.45327890673535104
      S11111.tib_ant.L0: 0.6287456029763652
      S11111.tib_ant-soleus.KF: -0.6195928805222058
      S00111.soleus.KF: 1.1538917906705382
      S00111.gastroc.KF: 1.5358176433549717
      S00011.vasti.KF: 1.9815225312677858
      S00011.vasti.C0: 0.2507579361695474
      S00011.vasti-knee_angle.pos_max: -0.3602166685508218
      S00011.hamstrings-pelvis_tilt.KP: 2.4073444545733866
      S00011.hamstrings-pelvis_tilt.KV: 0.6494963447988168
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.024183962289482316
      S00011.glut_max-pelvis_tilt.KP: 5.223299677246716
      S00011.glut_max-pelvis_tilt.KV: 0.7449125092701956
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: -0.007434302185799373
      S00011.iliopsoas-pelvis_tilt.KP: -2.6841374528498356
      S00011.iliopsoas-pelvis_tilt.KV: -0.3942755303914538
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.3263397572130179
      S00100.iliopsoas.C0: 0.8964229766442501
      S00100.glut_max.C0: -0.061848199888571036
      S11000.iliopsoas.KL: 0.8356296633633526
      S11000.iliopsoas.L0: 0.6900105172557299
      S11000.iliopsoas-pelvis_tilt.KP: 0.817511722707457
      S11000.iliopsoas-pelvis_tilt.KV: 0.14398582627335615
      S11000.iliopsoas-pelvis_tilt.P0: 0.0018319555551566877
      S11000.iliopsoas-hamstrings.KL: -0.5210554459756006
      S11000.iliopsoas-hamstrings.L0: 1.0331411209532082
      S11000.hamstrings.KF: 0.1080494072742802
      S11000.glut_max.KF: 0.5491833577411825
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
