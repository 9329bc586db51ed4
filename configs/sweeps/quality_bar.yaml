# The quality bar as a sweep (`skillagent sweep`, docs/training.md; bench/train_all.sh runs
# it): the three contact skills and the paper's direction-only PR-PR / RV-RV variants, seeds 1-3,
# each trained policy and the classical baseline evaluated on the same 500 episodes of eval seed
# 12345. The bar: success >= 0.98 and the policy's force figure within 1.1x the classical
# controller's (PC1-PC1: the force rmse, and detach and overforce rates <= 0.01), and
# RV-RV's final direction error <= 3 deg and PC1-PC1's settled force RMSE (after the first 20
# steps) no worse than the PI's.
seeds: [1, 2, 3]
eval:
  episodes: 500
  seed: 12345
  baseline: classical
jobs:
  - name: PR-PR
    config: ../train/pr_pr.yaml
    bar: {success: 0.98, ratio: 1.1}
  - name: RV-RV
    config: ../train/rv_rv.yaml
    bar: {success: 0.98, ratio: 1.1, dir_error_deg: 3}
  - name: PC1-PC1
    config: ../train/pc1_pc1.yaml
    metric: force_rmse_n
    bar: {success: 0.98, ratio: 1.1, detach: 0.01, penalty: 0.01, settled: 1.0}
  - name: PR-PR
    variant: direction_only
    config: ../train/pr_pr_direction_only.yaml
  - name: RV-RV
    variant: direction_only
    config: ../train/rv_rv_direction_only.yaml
