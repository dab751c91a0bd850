"""Benchmarks: commands that print figures (`exo-gait bench ...`); tests never assert on time.
The ROS 2 graph's (`exo-gait bench graph`) starts nodes, so it is exo_gait.ros.bench_graph."""
