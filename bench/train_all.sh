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
printf "skill\tvariant\tseed\ttrain_s\tsteps_per_s\tsuccess\tmean_abs_force_n\tforce_rmse_n\tdetach\tpenalty\tclassical_mean_abs_force_n\tclassical_force_rmse_n\n" > "$table"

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
print("\t".join(str(x) for x in [skill, variant, seed, round(t["wall_s"], 1), round(t["steps_per_s"]),
      g(e, "success_rate"), g(e, "mean_abs_force_n"), g(e, "force_rmse_n"), g(e, "detach_rate"),
      g(e, "penalty_rate"), g(c, "mean_abs_force_n"), g(c, "force_rmse_n")]))
PY
  done
}

direction_only_config() {  # writes a train config whose env uses action: direction_only
  local name=$1
  local env=$out/${name}_direction_only_env.yaml
  sed 's/^  mode: .*/  mode: direction_only/' "configs/envs/$name.yaml" |
    sed "s#^model: ../../#model: $PWD/#" > "$env"
  sed "s#^env: .*#env: $PWD/$env#" "configs/train/$name.yaml" > "$out/${name}_direction_only.yaml"
}

run PR-PR default configs/train/pr_pr.yaml configs/envs/pr_pr.yaml
run RV-RV default configs/train/rv_rv.yaml configs/envs/rv_rv.yaml
run PC1-PC1 default configs/train/pc1_pc1.yaml configs/envs/pc1_pc1.yaml
for name in pr_pr rv_rv; do
  direction_only_config $name
  skill=$(echo $name | tr a-z A-Z | tr _ -)
  run "$skill" direction_only "$out/${name}_direction_only.yaml" "$out/${name}_direction_only_env.yaml"
done
column -t -s $'\t' "$table"
