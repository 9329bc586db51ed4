# PC1-PC1 (wipe), paper section 4.2-4.3. Units in key names.
skill: PC1-PC1
model: ../../models/training/pc1_pc1.xml
sim:
  timestep_s: 0.005
  substeps: 10
episode:
  max_steps: 80          # t_max
  step_m: 0.005
  ramp_steps: 3
  settle_s: 0.15
hand:
  weld_stiffness_n_per_m: 5000
  weld_damping_ratio_s: 0.02
  wrist_stiffness_nm_per_rad: 1250
  impedance_d: 0.9
contact:
  stiffness_n_per_m: [3000, 8000]     # a soft wiping pad
  damping_ratio_s: 0.002
  friction: [0.2, 0.4]
observation:
  noise_floor_n: 0.5
  f_step_n: 1.0
  # The paper's observation plus the previous 2 (observation, action) pairs: the policy can then
  # integrate like the PI (memoryless: rmse 1.3x the PI's; 1 step: 1.1-1.3x; 2: 0.96-1.05x).
  history_steps: 2
  # Not the running sum of the normal force error (session 5: settled RMSE 0.67 -> 0.48 N for a
  # policy acting alone): with action.residual the PI below keeps that integral, and a residual
  # policy that also saw it settled worse (0.36 / 0.51 N against 0.32 / 0.37 N without it,
  # seeds 1 / 2; docs/training.md, session 8).
  error_integral: false
  # The normal force error e_n = (df/|df|).n (f_desk + 1/2) f_step the ten values above encode,
  # as one more input (a product a tanh network only approximates): with the residual, settled
  # RMSE 0.32-0.37 -> 0.25-0.27 N and force RMSE 1.01x -> 0.91-0.96x the PI's.
  normal_error: true
randomisation:
  max_error_deg: 10
  surface_tilt_deg: [0, 10]
  initial_force_n: [1, 4]
thresholds:
  delta_zero_n: 0.5       # F-u below: detached
  delta_collision_n: 26   # informational: f_desk > f_max is the paper's overforce test
  safety_stop_n: 400
  target_force_n: 10      # f_c
  f_max: 15
  # |F-u - f_c| / f_step without the floor: errors under 1 N still cost, so a policy has a reason
  # to settle (normal_floor, f_desk of F-u - f_c, left a +-1 N oscillation); "paper": of |df|
  reward_force_error: normal
action:
  dn_max_m: 0.003
  # The policy's d_n is a correction added to the classical PI's below on the same observation
  # (residual policy learning): the learned law keeps the PI's integral action, so a constant
  # disturbance (a drifting normal, the network's own bias) is rejected. The baselines act as
  # corrections too: classical is the zero correction, open loop cancels the PI.
  residual: classical
reward:
  # - 5 |a_t|: the correction's price. It is spent where it pays (the first steps' transient) and
  # left at zero where the PI's integral settles the force: 200k steps, seeds 1-3, settled RMSE
  # 0.200 / 0.272 / 0.258 -> 0.179 / 0.225 / 0.235 N (PI 0.208), a 4x stiffer hand 1.37-2.20x ->
  # 0.91-1.07x the PI's RMSE (docs/training.md, session 9).
  action_cost: 5
classical:
  kp_m_per_n: 0.0002
  ki_m_per_n: 2e-05
  tuned: "skillagent tune: 20 candidates x 200 episodes, seed 777: success 1.000, force_rmse_n 0.991"
