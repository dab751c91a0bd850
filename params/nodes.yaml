# Parameters of every exo_gait node, in ROS 2's `node: ros__parameters:` form.
# Use: ros2 run exo_gait <node> --ros-args --params-file params/nodes.yaml
#      (or python -m exo_gait.ros.<node> --ros-args --params-file params/nodes.yaml)
# Units: s, N·m, rad. Commented defaults are the nodes' own.
simulator:
  ros__parameters:
    condition: healthy          # impairment condition (exo_gait.physics.impairments)
    reflex_file: ""             # "" = params/reflex/<condition>.yaml or healthy.yaml
    physics: ""                 # a name of params/physics.yaml or a .scone/.zml file; "" = its default
    mode: lockstep              # lockstep | realtime
    duration: 0.0               # s of sim time, 0 = until stopped
    control_period: 0.01        # s: /joint_states and exo command period
    clock_period: 0.01          # s: /clock period
    command_timeout: 0.05       # s: older commands give zero torque
    torque_limit: 50.0          # N·m clamp of exo commands
    actuator: ""                # the exo drive model: a params/actuator/ name or YAML ("" = ideal)
    command_wait: 0.25          # s wall (lockstep): longest wait for a period's command
    excitation_warn: 1.0        # s wall (lockstep): warn when the reflex controller is silent this long
    max_lag: 0.01               # s wall (realtime): a step further behind its slot slips the wall clock (less: caught up)
    require_policy: false       # wait at start for an assist policy's first command (lockstep: every period's)
    # joint_state_subscribers: [assist_policy]  # at start, wait for these nodes to subscribe /joint_states
    start_timeout: 30.0         # s wall: longest wait for peers at start
    on_fall: stop               # stop | reset | continue
    qos_depth: 1000
    realtime_priority: 0        # realtime: SCHED_FIFO priority 1-99 where permitted (exo-gait up --mode realtime: 50)
reflex_controller:
  ros__parameters:
    condition: healthy
    reflex_file: ""
    physics: ""                 # the simulator's (its physics step and control step)
    leg_state_period: 0.01      # s between /leg_states messages
    qos_depth: 1000
    realtime_priority: 0        # SCHED_FIFO priority 1-99 where permitted (exo-gait up --mode realtime: 50)
assist_policy:
  ros__parameters:
    use_sim_time: true
    policy: zero                # zero | pd | path to a policy file (.pt from exo-gait train)
    kp: [0.0, 0.0, 0.0, 0.0]    # N·m/rad (pd), hip_r, knee_r, hip_l, knee_l; 0: joint damping only
    kd: [0.5, 0.5, 0.5, 0.5]    # N·m·s/rad (pd)
    q_target: [0.0, 0.0, 0.0, 0.0]  # rad (pd)
    control_period: 0.01        # s
    qos_depth: 1000
    diagnostics_period: 1.0     # s between /diagnostics reports of the safety supervisor while nothing changes
    # safety supervisor (exo_gait.control.supervisor): the envelope the policies are trained on (bags/' gaits + 0.2 rad)
    supervisor_envelope_joints: [hip_flexion_r, knee_angle_r, ankle_angle_r, hip_flexion_l, knee_angle_l, ankle_angle_l]
    supervisor_envelope_min: [-1.35, -1.60, -0.55, -1.35, -1.60, -0.55]  # rad
    supervisor_envelope_max: [1.40, 0.35, 0.70, 1.40, 0.35, 0.70]        # rad
    supervisor_tilt_rate_limit: 2.5       # rad/s, |pelvis_tilt rate| (the pelvis IMU)
    supervisor_fall_height_fraction: 0.87 # a fall: pelvis_ty below this fraction of its start
    supervisor_fall_tilt: 1.0             # rad, a fall: |pelvis_tilt| beyond this
    supervisor_stale_timeout: 0.025       # s without a joint state: stale sensing
    supervisor_ramp_time: 0.1             # s from full torque to zero (and back)
    supervisor_clear_time: 0.2            # s clean after a transient fault before the ramp back up (a fall: until activate)
dtw_evaluator:
  ros__parameters:
    use_sim_time: true
    reference_bag: ""           # healthy reference gait bag; "": the default physics' (bags/thesis/healthy)
    window: 5.0                 # s of joint states evaluated
    features: positions         # positions (rad, pelvis_tx zeroed: exo-gait evaluate's) | observation (18-d)
    period: 1.0                 # s between evaluations
    qos_depth: 1000
bag_recorder:
  ros__parameters:
    output: bags/recording
    topics: [/clock, /joint_states, /exo_effort_controller/commands, /muscle_excitation, /leg_states, /gait_evaluation, /gait_evaluation/dtw]
    overwrite: false
    drain: 0.5                  # s without messages before the bag is closed at a stop
bag_player:
  ros__parameters:
    bag: ""
    topics: [""]                # [""] = every topic of the bag
    rate: 1.0                   # 0 = as fast as possible
    publish_clock: true
    wait_for_subscribers: 0
    start_delay: 0.2
