# RV-RV (door on a hinge), paper section 4.2-4.3. Units in key names.
skill: RV-RV
model: ../../models/training/rv_rv.xml
sim:
  timestep_s: 0.005
  substeps: 10
episode:
  max_steps: 200         # time-out; the episode ends at the goal angle
  step_m: 0.005
  ramp_steps: 3
  settle_s: 0.1
hand:
  weld_stiffness_n_per_m: 5000
  weld_damping_ratio_s: 0.02
  wrist_stiffness_nm_per_rad: 6.25    # soft wrist: a stiff one locks the initial error in as torque
  impedance_d: 0.9
contact:
  stiffness_n_per_m: [10000, 30000]   # the grasp (hand-handle weld)
  damping_ratio_s: 0.002
  friction: 0.3
observation:
  noise_floor_n: 0.5
  f_step_n: 1.0
randomisation:
  max_error_deg: 15
  radius_m: [0.4, 0.6]
  hinge_damping_nms: [0.5, 2.0]
  hinge_tilt_deg: [0, 15]             # the true hinge off the demonstrated axis (a robot's demonstration error)
thresholds:
  delta_zero_n: 0.5
  delta_collision_n: 20
  safety_stop_n: 400
  goal_angle_deg: 60
reward:
  # - 1 N per degree between c_t and the true direction (a privileged term: the simulator's truth,
  # never observed). The rules are judged in c_t's frame, so the frame must be the constraint's:
  # RV-RV's estimate followed the door 37 deg off (it tracked by yielding), 1.7 deg with it, at
  # 0.93x the classical force; PR-PR 2.1 -> 0.9 deg and 1.125x -> 1.04x (docs/experiments/2026-12-robustness-and-budgets.md).
  direction_cost_n_per_deg: 1.0
action:
  mode: direction_and_yield
  dc_max: 0.05
  yield_max_m: 0.005
  # The policy's action is a correction added to the classical admittance's below on the same
  # observation (residual policy learning): training starts from a law that opens the door, and
  # 600k steps (51.6 s on 2 threads, the median of 8 runs, float32 learner) reach 0.77-0.88x its
  # force on seeds 1-3 where the policy alone needs 800k; every robustness row holds
  # (docs/training.md).
  residual: classical
classical:
  direction_gain: 0.02
  lateral_gain_m_per_n: 0.0001
  dead_band_n: 0.5
  tuned: "skillagent tune: 16 candidates x 200 episodes, seed 777: success 1.000, mean_abs_force_n 2.346"
