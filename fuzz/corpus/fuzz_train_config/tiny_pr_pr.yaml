# A tiny PR-PR training: the seed checkpoints of fuzz/corpus/fuzz_checkpoint.
env: ../envs/pr_pr.yaml
n_envs: 2
total_steps: 32
seed: 3
ppo: {n_steps: 16, batch_size: 16, n_epochs: 1, learning_rate: 3.0e-4}
policy: {hidden: [4]}
eval: {every_steps: 16, episodes: 2, seed: 5}
checkpoint: {every_iterations: 1}
