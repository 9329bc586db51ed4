#!/usr/bin/env bash
# Bit-identity proof of a refactor (e.g. moving the skill agent into skills/): runs the same
# evaluations and short trainings with two skillagent binaries and compares every output.
#
#   bench/agent_parity.sh BEFORE AFTER        # each a skillagent binary or a build dir
#   bench/agent_parity.sh run BIN OUT_DIR     # one side only (e.g. record "before" first)
#   bench/agent_parity.sh compare DIR_A DIR_B # compare two recorded sides
#
# PARITY_OUT (default /tmp/parity) holds before/ and after/. Eval JSONs must match exactly (they
# have no timing fields); training: summary.json without its timing fields and with the run
# folder's path normalised, progress.csv without time/fps and time/time_elapsed, the
# checkpoints record by record without their timers (run/*_s). Exit 0: identical.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
export OMP_WAIT_POLICY=passive

resolve() {  # a binary or a build dir -> the binary
  if [[ -d "$1" ]]; then echo "$1/cli/skillagent"; else echo "$1"; fi
}

run_side() {
  local bin out
  bin="$(resolve "$1")"
  out="$2"
  [[ -x "$bin" ]] || { echo "not an executable: $bin" >&2; exit 2; }
  rm -rf "$out"
  mkdir -p "$out"
  local log="$out/log.txt"
  ev() {  # name, then eval arguments
    local name="$1"
    shift
    "$bin" eval --seed 12345 --threads 2 --json "$out/$name.json" "$@" >>"$log" 2>&1
  }
  local e c
  for e in pr_pr rv_rv pr_pr_direction_only rv_rv_direction_only; do
    for c in open-loop classical direction-only; do
      ev "${e}_${c}" --env "configs/envs/$e.yaml" --controller "$c" --episodes 500
    done
  done
  for c in open-loop classical; do
    ev "pc1_pc1_${c}" --env configs/envs/pc1_pc1.yaml --controller "$c" --episodes 500
  done
  for e in pr_pr rv_rv pc1_pc1; do
    ev "${e}_policy" --env "configs/envs/$e.yaml" --policy "models/policies/$e.h5" --episodes 500
  done
  local v
  for v in OP-PR PR-OP; do
    ev "pr_pr_${v}_classical" --env configs/envs/pr_pr.yaml --termination "$v" \
      --controller classical --episodes 200
    ev "pr_pr_${v}_policy" --env configs/envs/pr_pr.yaml --termination "$v" \
      --policy models/policies/pr_pr.h5 --episodes 200
  done
  for v in OR-RV RV-OR; do
    ev "rv_rv_${v}_classical" --env configs/envs/rv_rv.yaml --termination "$v" \
      --controller classical --episodes 200
    ev "rv_rv_${v}_policy" --env configs/envs/rv_rv.yaml --termination "$v" \
      --policy models/policies/rv_rv.h5 --episodes 200
  done
  for e in rv_rv pc1_pc1 pr_pr; do
    "$bin" train "configs/train/$e.yaml" --out "$out/run_$e" --total-steps 30000 --threads 2 \
      >>"$log" 2>&1
    ev "${e}_checkpoint" --env "configs/envs/$e.yaml" --checkpoint "$out/run_$e" --episodes 500
  done
  echo "recorded $(ls "$out"/*.json | wc -l) evaluations and 3 trainings in $out ($bin)"
}

# Normalised copies of the training outputs (timing fields dropped, run folder path replaced).
normalise_run() {
  local run="$1" dst="$2"
  mkdir -p "$dst"
  # Every key ending in _s is a time or a rate (wall_s, rollout_s, eval_s, steps_per_s, ...).
  jq -S --arg dir "$run" 'with_entries(select(.key | endswith("_s") | not))
        | walk(if type == "string" then sub($dir; "RUN") else . end)' \
    "$run/summary.json" >"$dst/summary.json"
  cut -d, -f3,4 --complement "$run/progress.csv" >"$dst/progress.csv"
  local f
  for f in config.yaml env_config.yaml; do cp "$run/$f" "$dst/$f"; done
}

# Two trainer checkpoints (ppo/checkpoint.h format) hold the same records, timing ones aside.
ckpt_equal() {
  python3 - "$1" "$2" <<'PY'
import struct, sys
def records(path):
    b = open(path, "rb").read()
    assert b[:8] == b"SAPPOCKP", path
    count = struct.unpack_from("<I", b, 12)[0]
    pos, out = 32, {}
    for _ in range(count):
        (ln,) = struct.unpack_from("<I", b, pos); pos += 4
        name = b[pos:pos + ln].decode(); pos += ln
        typ = b[pos]; pos += 1
        (n,) = struct.unpack_from("<Q", b, pos); pos += 8
        size = n * 8 if typ in (1, 2) else n
        out[name] = (typ, b[pos:pos + size]); pos += size
    # run/wall_s, run/rollout_s, run/learn_s, run/eval_s: wall-clock seconds.
    return {k: v for k, v in out.items() if not (k.startswith("run/") and k.endswith("_s"))}
a, b = records(sys.argv[1]), records(sys.argv[2])
diff = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
if diff:
    print("  records differ:", ", ".join(diff[:10]))
sys.exit(1 if diff else 0)
PY
}

compare_sides() {
  local a="$1" b="$2" bad=0 n=0 f name
  for f in "$a"/*.json; do
    name="$(basename "$f")"
    n=$((n + 1))
    if ! cmp -s "$f" "$b/$name"; then
      echo "DIFFERENT: $name"
      diff <(jq -S . "$f") <(jq -S . "$b/$name") | head -20 || true
      bad=$((bad + 1))
    fi
  done
  local tmp run
  tmp="$(mktemp -d)"
  for run in "$a"/run_*; do
    name="$(basename "$run")"
    normalise_run "$run" "$tmp/a/$name"
    normalise_run "$b/$name" "$tmp/b/$name"
    for f in summary.json progress.csv config.yaml env_config.yaml; do
      n=$((n + 1))
      if ! cmp -s "$tmp/a/$name/$f" "$tmp/b/$name/$f"; then
        echo "DIFFERENT: $name/$f"
        diff "$tmp/a/$name/$f" "$tmp/b/$name/$f" | head -20 || true
        bad=$((bad + 1))
      fi
    done
    for f in "$run"/checkpoints/*.ckpt; do
      n=$((n + 1))
      if ! ckpt_equal "$f" "$b/$name/checkpoints/$(basename "$f")"; then
        echo "DIFFERENT: $name/checkpoints/$(basename "$f")"
        bad=$((bad + 1))
      fi
    done
  done
  rm -rf "$tmp"
  if ((bad == 0)); then
    echo "IDENTICAL: all $n outputs match ($a vs $b)"
  else
    echo "DIFFERENT: $bad of $n outputs differ ($a vs $b)"
    return 1
  fi
}

case "${1:-}" in
  run) run_side "$2" "$3" ;;
  compare) compare_sides "$2" "$3" ;;
  "" | -h | --help) sed -n 2,13p "$0"; exit 2 ;;
  *)
    OUT="${PARITY_OUT:-/tmp/parity}"
    run_side "$1" "$OUT/before"
    run_side "$2" "$OUT/after"
    compare_sides "$OUT/before" "$OUT/after"
    ;;
esac
