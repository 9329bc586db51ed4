#!/usr/bin/env bash
# The main job: build, train the three contact skills (PR-PR, RV-RV, PC1-PC1) with their default
# configs, export each policy to an HDF5 policy file, evaluate it through the inference runtime
# beside the open-loop and classical baselines on the same 500 episodes, write the reports; then
# run the task models (drawer, fridge door, wipe) with the trained policies on the simulated
# Fetch and Nextage (the same task files on both) and write their reports and videos.
#   scripts/demo.sh [OUT_DIR]        (default out/demo; runs go to runs/demo/)
# A finished run (runs/demo/<skill>/summary.json) is reused; delete it to train again.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
threads=${THREADS:-2}
# Idle OpenMP threads that spin starve the working ones on a busy 2-vCPU machine.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}

scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target skillagent >/dev/null
sa=build/cli/skillagent
mkdir -p "$out/policies" runs/demo

for skill in pr_pr rv_rv pc1_pc1; do
  run=runs/demo/$skill
  if [ ! -f "$run/summary.json" ]; then
    rm -rf "$run"
    echo "== training $skill ($threads threads)" >&2
    "$sa" train "configs/train/$skill.yaml" --out "$run" --threads "$threads"
  else
    echo "== reusing $run" >&2
  fi
  "$sa" export "$run" -o "$out/policies/$skill.h5" \
      --command "$sa train configs/train/$skill.yaml --out $run --threads $threads" >/dev/null
  echo "== evaluating $skill: policy (runtime) beside open-loop and classical, 500 episodes" >&2
  "$sa" eval --env "configs/envs/$skill.yaml" --policy "$out/policies/$skill.h5" \
      --episodes 500 --seed 12345 --threads "$threads" --json "$out/$skill.json" \
      --report "$out/$skill"
done

# The skill agents on the robots: the same task files on both robots, the policies just trained.
trials=${TRIALS:-20}
runs_html=""
video_ok=0
if "$sa" run --help 2>/dev/null | grep -q -- "--video" && command -v xvfb-run >/dev/null &&
   command -v ffmpeg >/dev/null; then
  video_ok=1
fi
for task in drawer open_fridge wipe; do
  for robot in fetch nextage; do
    dir=$out/run_${task}_$robot
    echo "== run $task on $robot: $trials trials, policy agents" >&2
    args=(run --task "configs/tasks/$task.yaml" --robot "configs/robots/$robot.yaml"
          --policies "$out/policies" --trials "$trials" --seed 1 --threads "$threads"
          --json "$dir.json" --report "$dir")
    if [ "$video_ok" = 1 ]; then
      xvfb-run -a "$sa" "${args[@]}" --video "$dir/${task}_$robot.mp4" || echo "run $task $robot: failed" >&2
    else
      "$sa" "${args[@]}" || echo "run $task $robot: failed" >&2
    fi
    runs_html+="<li><a href=\"run_${task}_$robot/index.html\">$task on $robot</a></li>"
  done
done

cat > "$out/index.html" <<HTML
<!doctype html><html><head><meta charset="utf-8"><title>SkillAgents demo</title></head><body>
<h1>SkillAgents demo</h1>
<ul>
<li><a href="pr_pr/index.html">PR-PR (peg in channel / drawer)</a></li>
<li><a href="rv_rv/index.html">RV-RV (door)</a></li>
<li><a href="pc1_pc1/index.html">PC1-PC1 (wipe)</a></li>
</ul>
<h2>Task models on the robots (skillagent run)</h2>
<ul>$runs_html</ul></body></html>
HTML
echo "demo: reports in $out/index.html, policy files in $out/policies/" >&2
