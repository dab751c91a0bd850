"""Controllers of the body: SCONE's GH2010 reflex controller (reflex.py, its description and
parameter files reflex_params.py), the reflex-controlled walker (walker.py), and the exoskeleton
side: what an assistance policy is and the built-in ones, zero and PD (exo_policies.py), and the
torque command guard every actuator runs (safety.py). The CMA-ES search of the reflex gains, which
scores gaits, is an experiment (exo_gait.experiments.optimize)."""
