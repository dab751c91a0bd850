# The physics of the body, by name: `--physics NAME` (exo-gait walk, robustness, evaluate,
# optimize-reflex), `physics:` in a training config's env section, the simulator node's `physics`
# parameter. `default` is what every command uses when it is not told. A `.scone`/`.zml` path works
# wherever a name does (its ModelHyfydy block sets the laws; dt and muscle_substeps then default to
# hyfydy's; it walks with hyfydy's reflex set and bags). `reflex` is the set every condition walks
# with unless told (a file, or a directory of per-condition sets), `bags` the folder of the gait bags
# recorded on that physics. exo_gait/physics/hyfydy.py reads this file; docs/physics.md says what each law is and
# what was measured.
default: thesis
physics:
  hyfydy: &hyfydy
    # SCONE's benchmark configuration of H0914 (Benchmark_230119...D30.config.scone: Hunt-Crossley
    # contact with Simbody's friction, M2012 muscles equilibrated with pennation, pnld joint limits,
    # Hyfydy's activation), with the reflex controller updated every physics step instead of the
    # config's 5 ms fixed control step (its D30 result walks either way; delay jitter needs it).
    scone: third_party/scone-h0914/Benchmark_230119.H0914.GH2010.D30.config.scone
    control_step: 0.0
    dt: 0.0005            # s: Hunt-Crossley contact converges at 0.5 ms (at 1 ms every SCONE result falls)
    muscle_substeps: 1    # M2012's damped fibre at 0.5 ms: the walks of 2 sub-steps within 0.01 m/s, 40 % cheaper
    reflex: params/reflex/healthy.yaml   # SCONE's D30 result, every condition (the body of record before `thesis`)
    bags: bags            # bags/<condition>/ recorded on this physics (make bags); bags/healthy is the reference
  thesis:
    # The body of record: Hyfydy's laws exactly as `hyfydy` above, with the healthy set optimized for
    # the thesis's setting (params/reflex/thesis_sets/healthy.yaml: a healthy gait on which the patients walk under
    # the reflex controller alone; docs/physics.md, "The thesis's setting"), and its bags in bags/thesis/.
    <<: *hyfydy
    reflex: params/reflex/thesis_sets   # healthy.yaml for every condition, <condition>.yaml where one has its own
    bags: bags/thesis
  benchmark:
    # SCONE's D30 benchmark as it was optimized: the D30 config with the model file beside it in
    # SCONE's scenarios/Benchmarks/230119.H0914.GH2010.D30/ (also Examples2/data/H0914.hfd, the
    # model ResultH0914Gait10.par was made with), whose material has dynamic_friction 0.6 where the
    # shipped third_party H0914.hfd has 0.9; the config's own 5 ms control step. All three SCONE
    # results reach their targets here (docs/physics.md); hyfydy keeps 0.9, under which the healthy
    # gait walks at the thesis's 1.2 +- 0.1 m/s (1.15 m/s; 1.08 at 0.6).
    scone: third_party/scone-h0914/Benchmark_230119.H0914.GH2010.D30.config.scone
    dynamic_friction: 0.6
    dt: 0.0005
    muscle_substeps: 1
    reflex: params/reflex/healthy.yaml
    bags: bags
  gait10:
    # SCONE's Gait_-_H0914_-_Hyfydy.scone (HfdConfigM2012Planar.zml): Hunt-Crossley contact with
    # Hyfydy's viscous friction, M2012 muscles, pnld limits, Hyfydy's activation.
    scone: third_party/scone-h0914/Gait_-_H0914_-_Hyfydy.scone
    dt: 0.0005
    muscle_substeps: 1
    reflex: params/reflex/healthy.yaml
    bags: bags
  gh2010:
    # HfdConfigGH2010Planar.zml: as gait10 with Geyer-Herr muscles.
    scone: third_party/scone-h0914/HfdConfigGH2010Planar.zml
    dt: 0.0005
    muscle_substeps: 2    # Geyer-Herr's undamped fibre needs 0.25 ms sub-steps
    reflex: params/reflex/healthy.yaml
    bags: bags
  mujoco:
    # The previous physics, for comparison and for the results made on it: MuJoCo's soft contact,
    # Geyer-Herr muscles with tau = 10 ms activation, linear soft limits, 1 ms steps.
    builtin: mujoco
    dt: 0.001
    muscle_substeps: 4
    reflex: params/reflex/mujoco          # per condition: <condition>.yaml re-optimized there, else healthy.yaml
    bags: bags/mujoco
