# The paper's exact action space (direction correction only), trained with rv_rv.yaml's settings for comparison.
# Defaults are SB3's unless noted; the rollout per iteration is n_steps x n_envs samples.
env: ../envs/rv_rv_direction_only.yaml
n_envs: 8
total_steps: 500000     # converges by 500k (docs/experiments/2026-12-ppo-defaults.md)
seed: 1
ppo:
  n_steps: 256            # per env (8 x 256 = 2048 samples per iteration, as SB3's n_steps)
  batch_size: 256         # minibatch
  n_epochs: 10
  learning_rate: 3.0e-4
  lr_schedule: linear     # annealed to 0 at total_steps
  gamma: 0.95             # SB3 0.99 left 3.1x classical force; 0.995 learned to end episodes by the safety stop (docs/experiments/2026-12-ppo-defaults.md)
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
  log_std_init: -1.0      # std 0.37 (SB3 default 0 explores too wildly here: 1.0 of a unit action)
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
