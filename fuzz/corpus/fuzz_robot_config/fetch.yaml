# Fetch robot adapter: the arm that carries the hand. Facts: data/robots/fetch_kinematics.yaml
# (fetch.urdf). Velocity limits are the URDF's. Lock the torso with `locked: true` below or
# `--lock torso_lift_joint` on the command line (the TRAC-IK reference table is torso fixed).
name: fetch
mjcf: ../../models/robots/fetch.xml
base_body: base_link        # robot base frame (on the floor between the wheels)
tool_site: tool             # gripper_link origin = grasp centre; z = approach, y = finger axis
ft_site: wrist_ft           # wrist force/torque sensors "wrist_force" / "wrist_torque"
# Joints the IK does not move (head, fingers, wheels) stay at 0 unless listed in `posture`.

# Ordered joints the IK may move. home = IK start and null-space posture target: a ready pose
# with the hand 0.6 m ahead at table height pointing down (the docs' all-zero "home" is a
# stretched, singular arm, a poor posture target).
joints:
  - {name: torso_lift_joint,    max_velocity: 0.1,   home: 0.1,  posture_weight: 0.5}
  - {name: shoulder_pan_joint,  max_velocity: 1.256, home: 0.0}
  - {name: shoulder_lift_joint, max_velocity: 1.454, home: -0.6}
  - {name: upperarm_roll_joint, max_velocity: 1.571, home: 0.0}
  - {name: elbow_flex_joint,    max_velocity: 1.521, home: 1.6}
  - {name: forearm_roll_joint,  max_velocity: 1.571, home: 0.0}
  - {name: wrist_flex_joint,    max_velocity: 2.268, home: 0.6}
  - {name: wrist_roll_joint,    max_velocity: 2.268, home: 0.0}

ik:
  max_iterations: 60          # per attempt (global solves)
  restarts: 150               # random restarts within the limits (global solves)
  tracking_iterations: 25     # a tracking solve: one attempt from the current q
  pos_tolerance_m: 1.0e-5
  rot_tolerance_rad: 1.0e-5
  rotation_scale_m: 0.2
  damping: 1.0e-7
  error_damping: 1.0
  max_step_rad: 0.4
  max_step_m: 0.05
  posture_gain: 0.1
  posture_min_error_m: 1.0e-4
  unreachable_pos_m: 0.01
  unreachable_rot_rad: 0.1

# The executor (docs/executor.md): where this robot works comfortably, how the hand hangs from
# the tool site's body, and how stiff the joint PD is.
workspace:
  position: [0.85, -0.10, 0.80] # world frame: the scene's `work` site is placed here
  yaw_deg: 0                    # the scene's depth (+x) points along the robot's +x
hand_coupling:                  # the training envs' compliant hand (5 kN/m, C/K = 20 ms)
  stiffness_n_per_m: 5000       # what the hand meets: the weld in series with the arm's servo
  arm_stiffness_n_per_m: 50000  # the servo at the tool, x25 gains: 28-190 kN/m by direction (press test)
  damping_ratio_s: 0.02
  wrist_stiffness_nm_per_rad: 1250
joint_pd:
  gain_scale: 25                # MJCF kp x 25, kv x 5 (same damping ratio)
  timestep_s: 0.001             # the stiff servo needs 1 ms (at 2 ms the explicit kv rings, docs/executor.md)
