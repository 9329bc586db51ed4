# Training the PC1-PC1 skill agent with PPO (ppo/, docs/training.md). Paper section 4: SB3 PPO.
# Defaults are SB3's unless noted; the rollout per iteration is n_steps x n_envs samples.
env: ../envs/pc1_pc1.yaml
n_envs: 8
total_steps: 200000    # meets the whole bar on seeds 1-3 inside 60 s on 2 threads (median 27.2 s, docs/training.md); longer budgets learn more settled error (docs/experiments/2026-12-residual-corrections.md)
seed: 1
env_overrides:
  # Beyond the evaluated ranges: errors to 18 deg (1.8x the evaluated 10 deg), a hand
  # coupling from 0.35x to 3x the 5 kN/m weld and contact stiffness 3-40 kN/m (robots differ).
  randomisation:
    max_error_deg: 18
    hand_stiffness_scale: [0.35, 3.0]
  contact:
    stiffness_n_per_m: [3000, 40000]
ppo:
  n_steps: 256            # per env (8 x 256 = 2048 samples per iteration, as SB3's n_steps)
  batch_size: 256         # minibatch
  n_epochs: 10
  learning_rate: 3.0e-4
  lr_schedule: linear     # annealed to 0 at total_steps
  gamma: 0.9              # SB3 0.99: rmse 1.46x classical (memoryless obs); 0.9: 1.30-1.33x (docs/experiments/2026-12-ppo-defaults.md)
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  target_kl: 0            # 0: no KL early stop
  normalize_advantage: true
  grad_shards: 2          # fixed: results do not depend on --threads
policy:
  hidden: [64, 64]
  activation: tanh
  log_std_init: -2.0      # std 0.14: a 0.37 std of the 3 mm d_n is a +-3 N force noise per step
normalize:
  obs: true
  reward: true
  clip_obs: 10
  clip_reward: 10
eval:
  every_steps: 50000
  # Evaluations from here on only: seeds 1-3's best checkpoints are their last (200k), and an
  # earlier evaluation (100 episodes) costs about 0.55 s of a 2-thread run (docs/experiments/2026-12-training-time.md).
  start_steps: 150000
  episodes: 100
  seed: 424242            # held out: never a training seed, and not the quality-bar seed 12345
checkpoint:
  every_iterations: 10
