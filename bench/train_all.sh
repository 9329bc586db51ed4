#!/usr/bin/env bash
# Trains PR-PR, RV-RV and PC1-PC1 (and the paper's direction-only PR-PR / RV-RV variants) for
# seeds 1 2 3 with the default configs, evaluates each trained policy and the classical baseline
# on 500 episodes of eval seed 12345, and prints a table (the training quality bar). A benchmark,
# not a test: it takes (skills x seeds) training runs. It is the sweep configs/sweeps/quality_bar.yaml
# (`skillagent sweep`, docs/training.md); RANKS=N spreads its 15 jobs over N MPI ranks.
#   bench/train_all.sh [BUILD_DIR] [THREADS]
#   RANKS=2 bench/train_all.sh build 1      # 2 ranks x 1 thread
#   SEEDS="1 2" EPISODES=100 replace the sweep's seeds and evaluation episodes.
#   RETRAIN=0 keeps finished runs (a finished job is not rerun); by default they are retrained.
# Then the robustness tables (bench/robustness.py): each skill's trained seeds beside the
# classical controller on the same episodes, over demonstration errors to 1.7x the default range
# and physics beyond the trained ranges. ROBUST_EPISODES=N per row (default 100); ROBUSTNESS=0
# skips them.
set -euo pipefail
# On a shared or oversubscribed machine, spinning OpenMP threads starve each other (PR-PR with
# --threads 2: 454 steps/s spinning vs 3201 passive): sleep instead of spinning.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
cd "$(dirname "$0")/.."
build=${1:-build}
threads=${2:-2}
ranks=${RANKS:-1}
out=${OUT:-runs/train_all}
sweep=configs/sweeps/quality_bar.yaml
if [ "${RETRAIN:-1}" = 1 ]; then rm -rf "$out"; fi
launch=()
if [ "$ranks" -gt 1 ]; then
  # Open MPI runs as root only when asked (containers); --oversubscribe: more ranks than cores.
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  launch=(mpirun --oversubscribe --bind-to none -np "$ranks")
fi
extra=()
if [ -n "${SEEDS:-}" ]; then extra+=(--seeds "${SEEDS// /,}"); fi      # e.g. SEEDS="1 2"
if [ -n "${EPISODES:-}" ]; then extra+=(--episodes "$EPISODES"); fi
"${launch[@]}" "$build/cli/skillagent" sweep "$sweep" --out "$out" --threads "$threads" \
    --json "$out/table.json" "${extra[@]}"
echo "train_all: $SECONDS s ($ranks rank(s) x $threads thread(s))"
if [ "${ROBUSTNESS:-1}" = 1 ]; then
  for pair in PR-PR:pr_pr RV-RV:rv_rv PC1-PC1:pc1_pc1; do
    name=${pair%%:*}
    skill=${pair##*:}
    runs=()
    for d in "$out/$name-default-s"*; do [ -d "$d" ] && runs+=(--checkpoint "$d"); done
    [ ${#runs[@]} -gt 0 ] || continue
    /usr/bin/python3 bench/robustness.py --skill "$skill" "${runs[@]}" --build "$build" \
        --episodes "${ROBUST_EPISODES:-100}" --threads "$threads" \
        --json "$out/robustness_$skill.json" | tee "$out/robustness_$skill.txt"
  done
  echo "train_all with robustness: $SECONDS s"
fi
