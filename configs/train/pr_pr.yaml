# Training the PR-PR skill agent with PPO (ppo/, docs/training.md). Paper section 4: SB3 PPO.
# Defaults are SB3's unless noted; the rollout per iteration is n_steps x n_envs samples.
env: ../envs/pr_pr.yaml
n_envs: 8
total_steps: 400000     # a correction to the admittance: seeds 1-3 at 0.99x / 0.99x / 1.02x classical (the policy alone: 1.2M, 1.03x / 0.97x / 0.91x)
seed: 1
# No env_overrides: as a correction to the admittance (action.residual in the env config) it
# trains on the default ranges; the law it corrects carries the robustness beyond them (every
# robustness row holds, 30 deg 1.00). The policy alone needs errors to 28 deg, hands x0.5-x2 and
# friction 0.1-0.6, and 1.2M steps (docs/experiments/2026-12-residual-corrections.md).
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
  # The float32 learner: 0.99x / 0.99x / 1.02x classical on seeds 1-3 (float64 0.99x /
  # 1.02x / 1.04x), every robustness row kept; learner 11.8-19.8 -> 4.7-6.0 s on 2 threads.
  learner_precision: float32
policy:
  hidden: [64, 64]        # 128-128 no better on the wide ranges (0.96 N vs 0.95 N), 4x the Act time
  activation: tanh
  log_std_init: -2.0      # std 0.14 (SB3 default 0 explores too wildly here: 1.0 of a unit action)
normalize:
  obs: true
  reward: true
  clip_obs: 10
  clip_reward: 10
eval:
  every_steps: 50000
  # Evaluations from here on only: seeds 1-3's best checkpoints are their last (401k), and an
  # earlier evaluation (100 episodes) costs about 0.35 s of a 2-thread run (docs/experiments/2026-12-training-time.md).
  start_steps: 250000
  episodes: 100
  seed: 424242            # held out: never a training seed, and not the quality-bar seed 12345
checkpoint:
  every_iterations: 10
