# The paper's exact action space (direction correction only), trained with pr_pr.yaml's settings for comparison.
# Defaults are SB3's unless noted; the rollout per iteration is n_steps x n_envs samples.
env: ../envs/pr_pr_direction_only.yaml
n_envs: 8
total_steps: 900000     # 600k: seed 5 stops at 1.35x classical, still improving (docs/experiments/2026-12-ppo-defaults.md)
seed: 1
env_overrides:
  # Train on demonstration errors up to 16.5 deg, 10% beyond the evaluated 15 deg. Without it
  # the seed-1 policy jams in one 14.8 deg episode of the quality bar (267 N peak, which alone
  # adds ~0.1 N to the mean |f|: 1.10x classical); with it no failure (docs/experiments/2026-12-ppo-defaults.md).
  randomisation:
    max_error_deg: 16.5
ppo:
  n_steps: 256            # per env (8 x 256 = 2048 samples per iteration, as SB3's n_steps)
  batch_size: 256         # minibatch
  n_epochs: 10
  learning_rate: 3.0e-4
  lr_schedule: linear     # annealed to 0 at total_steps
  gamma: 0.9              # SB3 0.99; 0.9 cuts the return variance of a per-step force cost (docs/experiments/2026-12-ppo-defaults.md)
  gae_lambda: 0.98        # SB3 0.95 (with 64-64: 1.02/1.22/1.09x classical for seeds 1/2/3)
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  target_kl: 0            # 0: no KL early stop
  normalize_advantage: true
  grad_shards: 2          # fixed: results do not depend on --threads
policy:
  hidden: [128, 128]      # 64-64 with lambda 0.98: seed 2 1.12x (docs/experiments/2026-12-ppo-defaults.md)
  activation: tanh
  log_std_init: -2.0      # std 0.14 (SB3 default 0 explores too wildly here: 1.0 of a unit action)
normalize:
  obs: true
  reward: true
  clip_obs: 10
  clip_reward: 10
eval:
  every_steps: 50000
  episodes: 100
  seed: 424242            # held out: never a training seed, and not the quality-bar seed 12345
checkpoint:
  every_iterations: 10
