# CMA-ES distribution mean after generation 54
# made by: exo-gait optimize-reflex --condition healthy --objective patient --model short_hamstring --model weak_hamstring --model weak_iliopsoas --perturb-walks 4 --perturb-fmax 0.2 --perturb-lopt 0.08 --init params/reflex/thesis/stageB1_g110.yaml --popsize 24 --variants 1 --rel-std 0.05 --generations 300 --duration 10 --seed 6 --nthread 2 --out params/reflex/thesis/stageC.yaml
reflex_controller:
  ros__parameters:
    controller: GH2010
    source: CMA-ES from params/reflex/thesis/stageB1_g110.yaml
    gains:
      initial_load: 0.2
      pelvis_tilt.offset: 0.0865724074691515
      hip_flexion_r.offset: 0.013159864427112075
      knee_angle_r.offset: 0.01085241851908847
      ankle_angle_r.offset: 0.11412701463517282
      hip_flexion_l.offset: -0.15344101370756322
      knee_angle_l.offset: 0.03761930008900553
      ankle_angle_l.offset: -0.0019310521948813029
      stance_load_threshold: 0.1629831701642404
      swing_load_threshold: .nan
      late_stance_threshold: 0.0
      liftoff_threshold: -1.0
      landing_threshold: 0.0
      liftoff_fade_load: 0.0
      S11111.tib_ant.KL: 0.4480024730829498
      S11111.tib_ant.L0: 0.5762936093922076
      S11111.tib_ant-soleus.KF: -0.6930073104036671
      S00111.soleus.KF: 1.099352110234785
      S00111.gastroc.KF: 1.4488949401639615
      S00011.vasti.KF: 2.1871463794434067
      S00011.vasti.C0: 0.24298212286557436
      S00011.vasti-knee_angle.pos_max: -0.31138692626501385
      S00011.hamstrings-pelvis_tilt.KP: 2.1670330053718936
      S00011.hamstrings-pelvis_tilt.KV: 0.6443253108436034
      S00011.hamstrings-pelvis_tilt.P0: -0.105
      S00011.hamstrings-pelvis_tilt.C0: -0.031230888106239404
      S00011.glut_max-pelvis_tilt.KP: 3.5687705837514554
      S00011.glut_max-pelvis_tilt.KV: 0.646653812546856
      S00011.glut_max-pelvis_tilt.P0: -0.105
      S00011.glut_max-pelvis_tilt.C0: 0.018927686017313726
      S00011.iliopsoas-pelvis_tilt.KP: -2.7435966215656444
      S00011.iliopsoas-pelvis_tilt.KV: -0.38152747610959953
      S00011.iliopsoas-pelvis_tilt.P0: -0.105
      S00011.iliopsoas-pelvis_tilt.C0: 0.26868081625435325
      S00100.iliopsoas.C0: 0.9591163701737206
      S00100.glut_max.C0: -0.019166577882964
      S11000.iliopsoas.KL: 0.6847489772719945
      S11000.iliopsoas.L0: 0.7267671927630444
      S11000.iliopsoas-pelvis_tilt.KP: 0.6601024170175448
      S11000.iliopsoas-pelvis_tilt.KV: 0.11242816149413984
      S11000.iliopsoas-pelvis_tilt.P0: 0.0463989685039488
      S11000.iliopsoas-hamstrings.KL: -0.5670752449903464
      S11000.iliopsoas-hamstrings.L0: 1.111383258716916
      S11000.hamstrings.KF: 0.11460203209464973
      S11000.glut_max.KF: 0.40129938448120955
      S11000.iliopsoas-pelvis_tx.KV: 0.0
      S11000.iliopsoas-pelvis_tx.V0: 1.2
      S11000.glut_max-pelvis_tx.KV: 0.0
      S11000.glut_max-pelvis_tx.V0: 1.2
