"""The body: the H0914 model (model/), its muscle–tendon units (muscles.py), impairments
(impairments.py) and the batched simulator that steps them in MuJoCo (sim.py; its physics_row is
the physics half of the walker's step, exo_gait.rollout.kernel)."""
