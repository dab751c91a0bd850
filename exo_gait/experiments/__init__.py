"""Experiments over the library: the CMA-ES search of the reflex gains (optimize.py, `exo-gait
optimize-reflex`), robustness of a gait (robustness.py), the experiment matrix as Ray tasks
(sweep/), the matrix beside the thesis (its tables matrix_tables.py, the comparison with another
matrix matrix_compare.py, the report of both matrix_report.py), the video of the healthy, pathological
and corrected gaits (animate.py, `exo-gait animate`) and the benchmarks (bench/).

The analyses behind the docs' tables and figures, each run as `python -m exo_gait.experiments.<module>`
from the repository root: gait_analysis (docs/notebook/gaits.md: weight transfer at heel strike, noise on the
cycle, the trade-off figure, the committed gaits' table), healthy_controller
(docs/results/healthy_controller.md), dtw_scale (docs/results/dtw_scale.md), steps_to_ratio
(docs/notebook/training_speed.md's sample efficiency) and thesis_tables (tests/data/thesis_tables.md from the
thesis's text)."""
