# A realistic powered hip-knee exoskeleton between the policy and the joints :
# exo_gait.control.actuator.ActuatorConfig fields, loaded by load_actuator("realistic") or by path
# (EnvConfig.actuator, the simulator node's `actuator` parameter, exo-gait walk/evaluate --actuator).
# The ideal device (the thesis's) is ActuatorConfig() / "": every field below at its default.
#
# Sources (found with the project's `search`; see docs/learning.md, "The device"):
# [QDD]  Yu, Huang, ..., Su, "Quasi-direct drive actuation for a lightweight hip exoskeleton with high
#        backdrivability and high bandwidth", IEEE/ASME Trans. Mechatronics 2020 (arXiv 2004.00467):
#        17.5 N·m nominal, 62.4 Hz torque bandwidth, 0.4 N·m backdrive torque; notes that series-elastic
#        actuators trade bandwidth for compliance.
# [SEA]  Sarkisian, Gabert, Lenzi, "Series-elastic actuator with two degree-of-freedom PID control
#        improves torque control in a powered knee exoskeleton", Wearable Technologies 2023.
# [KNEE] "Design and validation of a backdrivable powered knee orthosis for partial assistance of
#        lower-limb musculature" (pmc.ncbi.nlm.nih.gov/articles/PMC8670722): 7:1 planetary gear,
#        23.9 N·m peak, < 2.68 N·m backdrive torque during walking.
# [IMU]  Yi et al., "Sensor-movement-robust angle estimation for 3-DoF lower limb joints" (arXiv
#        1910.07240): IMU joint-angle RMS error below 2 deg in level walking.
# [ROS]  this project's graph: on a busy host the exoskeleton command path's step lateness was
#        p50 2.4 ms, p99 44 ms; the policy acts every 10 ms and the driver holds it (zero-order hold).

# 20 ms: one 10 ms control period of hold plus transport and the driver's cycle; the middle of the
# 10/20/30 ms ladder the robustness suite tests and of the 5-20 ms typical of a PC-to-driver link [ROS]. An assumption
# of the link, not a published device figure.
latency_s: 0.02
# 15 Hz: a geared / series-elastic drive, well below a quasi-direct drive's 62.4 Hz [QDD] (SEAs
# compromise bandwidth [QDD, SEA]); inside the 10-30 Hz usual for hip and knee exoskeleton torque loops.
bandwidth_hz: 15.0
# 1000 N·m/s = 10 N·m per 10 ms control period: the torque a 15 Hz loop slews for a 10 N·m step
# (2π·15·10 ≈ 940 N·m/s), rounded; it binds on the matrix policies' 3-14 N·m per 10 ms changes. Derived,
# not published.
rate_limit_nm_per_s: 1000.0
# Joint encoders: a 14-bit absolute encoder resolves 2π/16384 = 0.38 mrad; 1 mrad covers quantization
# and mounting. Velocities from differentiated, filtered encoders: 0.02 rad/s. Assumptions within
# common encoder specifications.
angle_noise_rad: 0.001
velocity_noise_rad_s: 0.02
# Pelvis IMU: tilt from sensor fusion ~1 deg (0.017 rad), the order of IMU angle errors in walking
# [IMU]; gyro rate noise 0.02 rad/s.
imu_tilt_noise_rad: 0.017
imu_rate_noise_rad_s: 0.02
# Drive transparency: Coulomb 0.5 N·m (between a QDD's 0.4 N·m [QDD] and a geared knee orthosis's
# < 2.68 N·m backdrive torque in walking [KNEE]), viscous 0.1 N·m·s/rad (0.5 N·m more at a 5 rad/s
# knee swing, still under [KNEE]'s 2.68 N·m).
viscous_nm_s_per_rad: 0.1
coulomb_nm: 0.5
coulomb_velocity_rad_s: 0.05
