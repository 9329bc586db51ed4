# Universal Robots UR5e adapter: a 6-DoF arm on a 0.70 m pedestal carries the hand. Facts:
# data/robots/ur5e_kinematics.yaml (the published DH table; joint speed 180 deg/s for all six).
name: ur5e
mjcf: ../../models/robots/ur5e.xml
base_body: base_link        # the pedestal top / arm base, x forward (the arm's q = 0 direction), z up
tool_site: tool             # 0.10 m out of the flange; z = approach (flange normal), y = finger axis
ft_site: wrist_ft           # wrist force/torque sensors "wrist_force" / "wrist_torque" (flange)

# Ordered joints the IK may move. home = IK start and null-space posture target: elbow up, the
# hand 0.55 m ahead at workspace height pointing forward (+x), fingers along y, the wrist well
# away from its singularity (wrist_2 at 90 deg). Tool at (0.551, 0.133, 0.801) in base_link.
joints:
  - {name: shoulder_pan_joint,  max_velocity: 3.141592653589793, home: 0.0}
  - {name: shoulder_lift_joint, max_velocity: 3.141592653589793, home: -1.15}
  - {name: elbow_joint,         max_velocity: 3.141592653589793, home: 2.25}
  - {name: wrist_1_joint,       max_velocity: 3.141592653589793, home: -1.10}
  - {name: wrist_2_joint,       max_velocity: 3.141592653589793, home: 1.5707963267948966}
  - {name: wrist_3_joint,       max_velocity: 3.141592653589793, home: -1.5707963267948966}

ik:
  max_iterations: 60
  restarts: 150
  tracking_iterations: 25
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
# The workspace lies 0.30 m to the right of the base axis: the door's 60 deg turn (the fridge
# handle swept to (-0.365, +0.268, 0) m of `work`, the hand turned about -z) needs ~2.1 rad of
# wrist_2, and the hand pointing +x at y = 0 has wrist_2 = 1.30, so the turn ended past the wrist
# singularity at wrist_2 = pi (3.43; IK unreachable in 2 of 20 door trials with the door-tracking
# RV-RV policy, peak door force 21-25 N). Here: wrist_2 0.80 at the handle, 2.65 at 60 deg
# (`robot ik`, base-frame poses), 0.5 rad clear of both singularities.
workspace:
  position: [0.70, -0.30, 0.80] # world frame (base_link is 0.70 m above the world origin)
  yaw_deg: 0
hand_coupling:
  stiffness_n_per_m: 5000       # what the hand meets: the weld in series with the arm's servo
  arm_stiffness_n_per_m: 50000  # the servo at the tool, x25 gains: 63-253 kN/m by direction at the workspace (J Kq^-1 J^T)
  damping_ratio_s: 0.02
  wrist_stiffness_nm_per_rad: 1250
joint_pd:
  gain_scale: 25                # MJCF kp x 25, kv x 5 (same damping ratio)
  timestep_s: 0.001             # the stiff servo needs 1 ms, as the others'; the wrists also need the MJCF's armature
