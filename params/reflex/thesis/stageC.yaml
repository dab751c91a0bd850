# exo_gait reflex parameters for condition 'healthy', CMA-ES generation 40, score 38.1610
# {"fall": 0.0, "speed": 0.0, "effort": 1.0902, "grf": 1.0143, "knee_limit": 1.5119, "asymmetry": 0.0, "ranges": 0.0, "stance": 0.0, "strike": 0.0, "total": 38.161, "fell": 0.0, "perturbed": 16.2104, "perturbed.fell": 0.0, "short_hamstring": 5.4419, "short_hamstring.fell": 0.0, "weak_hamstring": 9.0248, "weak_hamstring.fell": 0.0, "weak_iliopsoas": 3.8677, "weak_iliopsoas.fell": 0.0}
# made by: exo-gait optimize-reflex --condition healthy --objective patient --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 4 --perturb-fmax 0.2 --perturb-lopt 0.08 --init params/reflex/thesis/stageB1_g110.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 6 --nthread 2 --out params/reflex/thesis/stageC.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageB1_g110.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.08521798909181022
      hip_flexion_r.offset: 0.008613585100910747
      knee_angle_r.offset: -0.004092927449001124
      ankle_angle_r.offset: 0.1275188924086824
      hip_flexion_l.offset: -0.12646414104474266
      knee_angle_l.offset: 0.03395383283332141
      ankle_angle_l.offset: 0.019782084662214552
      stance_load_threshold: 0.171089138496944
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.45452887572457806
      S11111.tib_ant.L0: 0.5994446313664247
      S11111.tib_ant-soleus.KF: -0.7193479925233734
      S00111.soleus.KF: 1.1258589798282808
      S00111.gastroc.KF: 1.4288215879547936
      S00011.vasti.KF: 2.341590475566996
      S00011.vasti.C0: 0.23816667039886139
      S00011.vasti-knee_angle.pos_max: -0.307081267472201
      S00011.hamstrings-pelvis_tilt.KP: 2.0280404859244108
      S00011.hamstrings-pelvis_tilt.KV: 0.665504894071669
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.048647675005144594
      S00011.glut_max-pelvis_tilt.KP: 3.3502636466182056
      S00011.glut_max-pelvis_tilt.KV: 0.613482961072879
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.026841702707486283
      S00011.iliopsoas-pelvis_tilt.KP: -2.7041926655280806
      S00011.iliopsoas-pelvis_tilt.KV: -0.36531430149281297
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.2628101735934112
      S00100.iliopsoas.C0: 1.0
      S00100.glut_max.C0: -0.028775048915491507
      S11000.iliopsoas.KL: 0.683734273633626
      S11000.iliopsoas.L0: 0.7497200052661522
      S11000.iliopsoas-pelvis_tilt.KP: 0.6593401425979168
      S11000.iliopsoas-pelvis_tilt.KV: 0.10936938317305421
      S11000.iliopsoas-pelvis_tilt.P0: 0.05064853344952711
      S11000.iliopsoas-hamstrings.KL: -0.5285569243328453
      S11000.iliopsoas-hamstrings.L0: 1.0898814276360054
      S11000.hamstrings.KF: 0.12285088212206258
      S11000.glut_max.KF: 0.3919266326177124
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
