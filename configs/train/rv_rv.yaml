# Training the RV-RV skill agent with PPO (ppo/, docs/training.md). Paper section 4: SB3 PPO.
# Defaults are SB3's unless noted; the rollout per iteration is n_steps x n_envs samples.
env: ../envs/rv_rv.yaml
n_envs: 8
total_steps: 600000     # a correction to the admittance (action.residual): 500k 0.84x / 0.97x / 0.86x, a 4x hand 1.33-1.59x; 600k 0.82x / 0.77x / 0.80x, 1.18-1.23x; float32 learner 0.88x / 0.77x / 0.81x, 1.21-1.29x (docs/experiments/2026-12-residual-corrections.md)
seed: 1
env_overrides:
  # Beyond the evaluated 15 deg: demonstration errors to 22 deg. With the direction cost the
  # estimate commits to the door; trained only to 15 deg it holds 0.875 at 22.5 deg (40
  # episodes), to 22 deg 0.925, and the default range's force stays at 1.02x the classical law
  # (to 28 deg with a hand of x0.5-4 it is 1.37x at 500k steps; docs/experiments/2026-12-robustness-and-budgets.md).
  randomisation:
    max_error_deg: 22
    # A hand coupling from half to four times the 5 kN/m weld (robots differ): with the 800k budget
    # the default range's force stays at 0.79-0.83x classical (seeds 1-3) and a 4x stiffer hand
    # holds 1.00 at 1.10-1.21x the classical force (trained on the weld alone: 0.84-0.98, 1.7x).
    hand_stiffness_scale: [0.5, 4.0]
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
  learner_precision: float32  # learner 21 -> 9 s per one-core job; bar and every robustness row kept (docs/experiments/2026-12-residual-corrections.md)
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
  # Evaluations from here on only: seeds 1-3's best checkpoints are at 550k / 600k / 450k, and an
  # earlier evaluation (100 episodes) costs about 0.6 s of a 2-thread run (docs/experiments/2026-12-training-time.md).
  start_steps: 400000
  episodes: 100
  seed: 424242            # held out: never a training seed, and not the quality-bar seed 12345
checkpoint:
  every_iterations: 10
