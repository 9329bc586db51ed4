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
  # Not the running sum of the normal force error (it helps a policy acting alone: settled RMSE
  # 0.67 -> 0.48 N): with action.residual the PI below keeps that integral, and a residual
  # policy that also sees it settles worse (0.36 / 0.51 N against 0.32 / 0.37 N without it,
  # seeds 1 / 2; docs/experiments/2026-12-residual-corrections.md).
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
  # The correction applied is sign(a) max(|a| - 0.15, 0): the network's small outputs where the
  # PI settles (a 0.03 bias is 0.1 mm per step, ~0.2 N) are exactly zero, so the PI's integral
  # holds f_c alone there. With action_cost 2, seeds 1-3: settled RMSE 0.179 / 0.225 / 0.235 ->
  # 0.192 / 0.193 / 0.196 N (PI 0.208) and RMSE 0.99-1.04x -> 0.97-0.99x the PI's
  # (docs/experiments/2026-12-residual-corrections.md).
  correction_dead_zone: 0.15
reward:
  # - 2 |a_t|: the correction's price, spent where it pays (the first steps' transient). Without
  # the dead zone 5 is best (settled 0.179-0.235 N); with it 2 (1: 0.199-0.221 N, 0: 0.203-0.213
  # N, 5: 0.189-0.208 N at RMSE 0.99-1.02x; docs/experiments/2026-12-residual-corrections.md).
  action_cost: 2
classical:
  kp_m_per_n: 0.0002
  ki_m_per_n: 2e-05
  tuned: "skillagent tune: 20 candidates x 200 episodes, seed 777: success 1.000, force_rmse_n 0.991"
