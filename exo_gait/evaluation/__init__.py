"""Judging gaits: walking conditions and recording their bags (walks.py), DTW/MSE/MAE
(metrics.py), gait statistics and the reflex objective (gait_stats.py), rollout evaluation against
the healthy reference (evaluate.py, `exo-gait evaluate`), the rolling evaluator of the dtw_evaluator
node (live.py), figures (plots.py) and the per-condition report (condition_report.py)."""
