#!/usr/bin/env bash
# Trains PR-PR, RV-RV and PC1-PC1 (and the paper's direction-only PR-PR / RV-RV variants) for
# seeds 1 2 3 with the default configs, evaluates each trained policy and the classical baseline
# on 500 episodes of eval seed 12345, and prints a table (issue 3's quality bar). A benchmark,
# not a test: it takes (skills x seeds) training runs.
#   bench/train_all.sh [BUILD_DIR] [THREADS]
set -euo pipefail
# On a shared or oversubscribed machine, spinning OpenMP threads starve each other (PR-PR with
# --threads 2: 454 steps/s spinning vs 3201 passive): sleep instead of spinning.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
cd "$(dirname "$0")/.."
build=${1:-build}
threads=${2:-2}
sa=$build/cli/skillagent
out=runs/train_all
mkdir -p "$out"
seeds=${SEEDS:-"1 2 3"}
episodes=${EPISODES:-500}
table=$out/table.tsv
printf "skill\tvariant\tseed\ttrain_s\trollout_s\tlearn_s\tsteps_per_s\tsuccess\tmean_abs_force_n\tforce_rmse_n\tdetach\tpenalty\tclassical\tratio\tbar\n" > "$table"

run() {  # skill variant train_config env_config
  local skill=$1 variant=$2 cfg=$3 env=$4
  "$sa" eval --env "$env" --controller classical --episodes "$episodes" --seed 12345 \
      --threads "$threads" --json "$out/$skill-$variant-classical.json" > /dev/null
  for seed in $seeds; do
    local dir=$out/$skill-$variant-s$seed
    rm -rf "$dir"
    "$sa" train "$cfg" --out "$dir" --seed "$seed" --threads "$threads" --json "$dir.train.json"
    "$sa" eval --env "$env" --checkpoint "$dir" --episodes "$episodes" --seed 12345 \
        --threads "$threads" --json "$dir.eval.json" > /dev/null
    /usr/bin/python3 - "$skill" "$variant" "$seed" "$dir.train.json" "$dir.eval.json" \
        "$out/$skill-$variant-classical.json" >> "$table" <<'PY'
import json, sys
skill, variant, seed, tr, ev, cl = sys.argv[1:]
t, e, c = (json.load(open(p)) for p in (tr, ev, cl))
g = lambda d, k: d.get(k) if d.get(k) is not None else float("nan")
e["penalty_rate"] = e.get("penalty_rate", e.get("overforce_rate"))  # PC1-PC1 calls it overforce
# Issue 3's bar: success >= 0.98 and the policy's force figure within 1.1x the classical
# controller's on the same episodes (PC1-PC1: rmse, detach and overforce <= 0.01).
key = "force_rmse_n" if skill == "PC1-PC1" else "mean_abs_force_n"
ratio = g(e, key) / g(c, key)
ok = g(e, "success_rate") >= 0.98 and ratio <= 1.1
if skill == "PC1-PC1":
    ok = ok and g(e, "detach_rate") <= 0.01 and g(e, "penalty_rate") <= 0.01
bar = ("met" if ok else "MISSED") if variant == "default" else "-"
print("\t".join(str(x) for x in [skill, variant, seed, round(t["wall_s"], 1),
      round(t["rollout_s"], 1), round(t["learn_s"], 1), round(t["steps_per_s"]),
      g(e, "success_rate"), round(g(e, "mean_abs_force_n"), 3), round(g(e, "force_rmse_n"), 3),
      g(e, "detach_rate"), g(e, "penalty_rate"), round(g(c, key), 3), "%.3fx" % ratio, bar]))
PY
  done
}

run PR-PR default configs/train/pr_pr.yaml configs/envs/pr_pr.yaml
run RV-RV default configs/train/rv_rv.yaml configs/envs/rv_rv.yaml
run PC1-PC1 default configs/train/pc1_pc1.yaml configs/envs/pc1_pc1.yaml
run PR-PR direction_only configs/train/pr_pr_direction_only.yaml configs/envs/pr_pr_direction_only.yaml
run RV-RV direction_only configs/train/rv_rv_direction_only.yaml configs/envs/rv_rv_direction_only.yaml
echo "train_all: $SECONDS s"
column -t -s $'\t' "$table"
