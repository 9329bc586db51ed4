#!/usr/bin/env bash
# The executor's quality bar in one command: runs every task file on every robot with
# every agent kind, the trained policies in their training envs at the same demonstration errors,
# the one-trial speed runs and the hardware-independence grep, then prints markdown tables that can
# be pasted into the README. A benchmark, never part of the test suite.
#
#   bench/executor_bar.sh [SKILLAGENT] [--trials N] [--seed S] [--threads T] [--out DIR]
#
#   SKILLAGENT  the binary (default build/cli/skillagent)
#   --trials N  randomised trials per run, and episodes per training-env eval (default 100)
#   --seed S    seed of the trials and episodes (default 1)
#   --threads T worker threads of the main runs and evals (default 2)
#   --out DIR   JSON results and logs (default out/executor_bar); OUT/table.md gets the output too
#
# A run that fails (non-zero exit, no JSON) is marked FAILED in the tables; the script goes on.
set -uo pipefail
# Sleep instead of spinning in OpenMP waits: spinning threads starve each other on a shared machine.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}

usage() { sed -n '7,14p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }

sa="" trials=100 seed=1 threads=2 out=""
while [ $# -gt 0 ]; do
  case $1 in
    --trials) trials=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --threads) threads=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "executor_bar: unknown option $1" >&2; usage ;;
    *) if [ -z "$sa" ]; then sa=$1; elif [ -z "$out" ]; then out=$1; else usage; fi; shift ;;
  esac
done
# Paths given on the command line are taken relative to where the script was called from.
root=$(cd "$(dirname "$0")/.." && pwd)
sa=$(realpath -m "${sa:-$root/build/cli/skillagent}")
out=$(realpath -m "${out:-$root/out/executor_bar}")
cd "$root" || exit 1
[ -x "$sa" ] || { echo "executor_bar: no binary $sa" >&2; exit 2; }
mkdir -p "$out"
rm -f "$out"/*.json "$out"/*.log "$out"/*.rc

robots="${ROBOTS:-fetch nextage ur5e}"  # ROBOTS="fetch" bench/executor_bar.sh ... runs a subset
tasks="drawer open_fridge wipe"
agent_kinds="policy classical open-loop"
start_s=$SECONDS
load_start=$(uptime)

# One command: its stdout and stderr go to OUT/NAME.log, its exit code to OUT/NAME.rc. A failure
# is reported on stderr and recorded, never fatal.
step() {  # name command...
  local name=$1; shift
  local t0=$SECONDS
  printf '%s\n' "$*" > "$out/$name.log"
  "$@" >> "$out/$name.log" 2>&1
  local rc=$?
  echo "$rc" > "$out/$name.rc"
  if [ "$rc" -ne 0 ]; then
    echo "executor_bar: $name FAILED (exit $rc), see $out/$name.log" >&2
  else
    echo "executor_bar: $name ok ($((SECONDS - t0)) s)" >&2
  fi
}

# 1. The main runs: task file x robot x agent kind, N randomised trials on T threads.
for t in $tasks; do
  for r in $robots; do
    for a in $agent_kinds; do
      step "${t}_${r}_${a}" "$sa" run --task "configs/tasks/$t.yaml" --robot "configs/robots/$r.yaml" \
          --agents "$a" --trials "$trials" --seed "$seed" --threads "$threads" \
          --json "$out/${t}_${r}_${a}.json"
    done
  done
done

# 1b. The pick-and-place demonstrations: classical skills only (pick, bring, place),
# so one agent kind; judged by the scenes' verdicts.
pick_place_tasks="place_on_plate shelf_sequence throw_away"
for t in $pick_place_tasks; do
  for r in $robots; do
    step "${t}_${r}" "$sa" run --task "configs/tasks/$t.yaml" --robot "configs/robots/$r.yaml" \
        --agents classical --trials "$trials" --seed "$seed" --threads "$threads" \
        --json "$out/${t}_${r}.json"
  done
done

# 2. Transfer: each contact skill's policy in its training env, same seed, same error range (the
# env's max_error_deg, which is also what `run` draws from at --error-scale 1).
ev() {  # skill env policy [termination]
  local name=eval_$1 env=$2 pol=$3 term=${4:-}
  step "$name" "$sa" eval --env "configs/envs/$env.yaml" --policy "models/policies/$pol.h5" \
      ${term:+--termination "$term"} --episodes "$trials" --seed "$seed" --threads "$threads" \
      --json "$out/$name.json"
}
ev OP-PR pr_pr pr_pr OP-PR
ev PR-OP pr_pr pr_pr PR-OP
ev OR-RV rv_rv rv_rv OR-RV
ev PC1-PC1 pc1_pc1 pc1_pc1

# 3. Speed: one nominal trial of each task file on each robot, one thread (policy agents).
for t in $tasks; do
  for r in $robots; do
    step "speed_${t}_${r}" "$sa" run --task "configs/tasks/$t.yaml" --robot "configs/robots/$r.yaml" \
        --agents policy --trials 1 --threads 1 --nominal --json "$out/speed_${t}_${r}.json"
  done
done

# 4. Hardware independence: nothing outside robots/ and configs/robots/ names a robot or a joint.
hw_pattern='fetch|nextage|ur5e|UR5e|Fetch|Nextage|torso_lift|RARM_|shoulder_|elbow_|wrist_(flex|roll)|CHEST_JOINT'
hw_dirs="skills policies envs executor configs/tasks models/scenes"
# shellcheck disable=SC2086
grep -rnE "$hw_pattern" $hw_dirs > "$out/hardware_grep.txt"

# 5. The tables.
/usr/bin/python3 - "$out" "$sa" "$trials" "$seed" "$threads" "$hw_pattern" "$hw_dirs" \
    "$((SECONDS - start_s))" "$(nproc)" "$load_start" "$(uptime)" "$(git rev-parse --short HEAD 2>/dev/null)" \
    "$(git status --porcelain --untracked-files=no 2>/dev/null | wc -l)" <<'PY' | tee "$out/table.md"
import json, math, os, re, sys

out, sa, trials, seed, threads, hw_pattern, hw_dirs, script_s, ncpu, load0, load1, commit, dirty = sys.argv[1:]
trials, threads = int(trials), int(threads)
robots = os.environ.get("ROBOTS", "fetch nextage ur5e").split()
tasks = ["drawer", "open_fridge", "wipe"]
kinds = ["policy", "classical", "open-loop"]
# The contact skills: (library name, as the task file writes it, task file, training env, policy,
# eval --termination, force figure key).
skills = [
    ("OP-PR", "drawer-open", "drawer", "pr_pr", "OP-PR", "mean_abs_force_n"),
    ("PR-OP", "drawer-close", "drawer", "pr_pr", "PR-OP", "mean_abs_force_n"),
    ("OR-RV", "door-open", "open_fridge", "rv_rv", "OR-RV", "mean_abs_force_n"),
    ("PC1-PC1", "wipe", "wipe", "pc1_pc1", None, "force_rmse_n"),
]
rel = lambda p: os.path.relpath(p, os.getcwd()) if p.startswith(os.getcwd()) else p

def load_run(name):
    """The JSON of OUT/name, or None when the command failed (non-zero exit or no JSON)."""
    try:
        if open(os.path.join(out, name + ".rc")).read().strip() != "0":
            return None
        return json.load(open(os.path.join(out, name + ".json")))
    except (OSError, ValueError):
        return None

def rc(name):
    try:
        return open(os.path.join(out, name + ".rc")).read().strip()
    except OSError:
        return "?"

def failed(name):
    return "FAILED (exit %s, `%s.log`)" % (rc(name), name)

def num(v, fmt="%.2f"):
    return fmt % v if isinstance(v, (int, float)) and math.isfinite(v) else "-"

def task_entry(run, skill, written):
    """The run's per-task summary of a skill (the first task that is it)."""
    for t in (run or {}).get("tasks", []):
        if t.get("skill") == skill or t.get("written") == written:
            return t
    return None

def success(run, name, skill, written):
    """Per-task success over the trials that reached the task, and how many did."""
    if run is None:
        return "FAILED"
    t = task_entry(run, skill, written)
    if t is None:  # no trial got that far
        return "- (0)"
    return "%.2f (%d)" % (t["success_rate"], t.get("reached", 0))

def force(t, skill):
    if t is None:
        return "-"
    if skill == "PC1-PC1":
        return "%s / %s" % (num(t.get("force_rmse_n")), num(t.get("settled_rmse_n")))
    return num(t.get("mean_abs_force_n"))

def top_failures(d, n=3):
    items = sorted((d or {}).items(), key=lambda kv: (-kv[1], kv[0]))
    s = "; ".join("%s x%d" % kv for kv in items[:n])
    if len(items) > n:
        s += "; (+%d kinds)" % (len(items) - n)
    return s or "none"

print("## Executor quality bar\n")
print("Machine: %s CPUs (`nproc`); `uptime` at the start: %s; at the end: %s" %
      (ncpu, load0.strip(), load1.strip()))
print("Tree: %s%s; binary `%s`; script wall time %s s.\n" %
      (commit or "?", " (+%s modified files)" % dirty if dirty.strip() != "0" else "", rel(sa), script_s))
print("Commands (`OMP_WAIT_POLICY=passive`; T in {drawer, open_fridge, wipe}, R in {fetch, nextage, ur5e},"
      " A in {policy, classical, open-loop}):\n")
print("```sh")
print("bench/executor_bar.sh %s --trials %d --seed %s --threads %d --out %s" % (rel(sa), trials, seed, threads, rel(out)))
print("skillagent run --task configs/tasks/T.yaml --robot configs/robots/R.yaml --agents A "
      "--trials %d --seed %s --threads %d --json OUT/T_R_A.json" % (trials, seed, threads))
for s, _, _, env, term, _ in skills:
    print("skillagent eval --env configs/envs/%s.yaml --policy models/policies/%s.h5%s --episodes %d "
          "--seed %s --threads %d --json OUT/eval_%s.json" %
          (env, env, " --termination " + term if term else "", trials, seed, threads, s))
print("skillagent run --task configs/tasks/T.yaml --robot configs/robots/R.yaml --agents policy "
      "--trials 1 --threads 1 --nominal --json OUT/speed_T_R.json")
print("grep -rnE \"%s\" %s" % (hw_pattern, hw_dirs))
print("```\n")

# --- Success and force per contact skill and robot.
print("### Contact skills on the robots (%d trials, seed %s, %d threads)\n" % (trials, seed, threads))
print("Per-skill success is over the trials that reached that task (in brackets: how many did);"
      " task-file success is over all %d trials (every task of the file succeeded)."
      " Force: mean |f| N (drawer, door), normal-force RMSE / settled RMSE N (wipe)."
      " IK: the policy run of the whole task file, summed over its trials: tracking solves / global"
      " re-solves / unreachable targets.\n" % trials)
print("| skill | robot | success policy | classical | open-loop | task file: policy / classical / open-loop "
      "| policy force | classical force | policy's top failures | IK (policy) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for s, written, tf, _, _, _ in skills:
    for r in robots:
        names = {a: "%s_%s_%s" % (tf, r, a) for a in kinds}
        runs = {a: load_run(n) for a, n in names.items()}
        cells = [success(runs[a], names[a], s, written) for a in kinds]
        whole = " / ".join(num(runs[a]["success_rate"]) if runs[a] else "FAILED" for a in kinds)
        pt, ct = task_entry(runs["policy"], s, written), task_entry(runs["classical"], s, written)
        if runs["policy"] is None:
            fails, ik = failed(names["policy"]), "-"
        else:
            fails = top_failures(pt.get("failures") if pt else None)
            k = runs["policy"].get("ik", {})
            ik = "%s / %s / %s" % (k.get("tracking_solves", "-"), k.get("global_resolves", "-"),
                                   k.get("unreachable", "-"))
        print("| %s (%s) | %s | %s | %s | %s | %s | %s | %s | %s | %s |" %
              (s, written, r, cells[0], cells[1], cells[2], whole, force(pt, s), force(ct, s), fails, ik))
bad = ["%s_%s_%s" % (t, r, a) for t in tasks for r in robots for a in kinds
       if load_run("%s_%s_%s" % (t, r, a)) is None]
if bad:
    print("\nFailed runs (logs in the output folder): " +
          ", ".join("`%s` (exit %s)" % (n, rc(n)) for n in bad))
print()

# Whole-trial first failures of the policy runs (what stopped the task file).
print("Policy runs, first failure of each failed trial:\n")
for tf in tasks:
    for r in robots:
        run = load_run("%s_%s_policy" % (tf, r))
        print("- %s on %s: %s" % (tf, r, failed("%s_%s_policy" % (tf, r)) if run is None
                                  else top_failures(run.get("failures"), 5)))
print()

# --- Transfer: the same policy in its training env and on the robots.
print("### Transfer: training env vs robot (the bar: robot figure within 1.5x the training env's)\n")
print("Training env: `eval --policy` on %d episodes, seed %s, same demonstration-error range."
      " Figure: mean |f| N (PR-PR, RV-RV family), normal-force RMSE N (PC1-PC1).\n" % (trials, seed))
print("| skill | figure | training env (success) | " + " | ".join("%s (success) | ratio" % r for r in robots) + " | bar |")
print("|---|---|---|" + "---|---|" * len(robots) + "---|")
for s, written, tf, _, _, key in skills:
    e = load_run("eval_" + s)
    base = e.get(key) if e else None
    row = ["%s (%s)" % (s, written), key,
           "%s (%s)" % (num(base), num(e.get("success_rate"))) if e else failed("eval_" + s)]
    verdict = []
    for r in robots:
        run = load_run("%s_%s_policy" % (tf, r))
        t = task_entry(run, s, written)
        v = t.get(key) if t else None
        if run is None:
            row += [failed("%s_%s_policy" % (tf, r)), "-"]
            verdict.append(None)
            continue
        row.append("%s (%s)" % (num(v), num(t["success_rate"]) if t else "-"))
        ok = isinstance(v, (int, float)) and isinstance(base, (int, float)) and base > 0
        ratio = v / base if ok else None
        row.append("%.2fx" % ratio if ratio is not None else "-")
        verdict.append(ratio)
    if any(x is None for x in verdict):
        row.append("-")
    else:
        row.append("met" if all(x <= 1.5 for x in verdict) else "MISSED")
    print("| " + " | ".join(row) + " |")
print()

# --- Speed.
print("### Speed\n")
print("One nominal trial (`--trials 1 --threads 1 --nominal`, policy agents): simulated seconds per"
      " wall second of the trial (goal >= 20x).\n")
print("| task file | robot | simulated s | trial wall s | real-time factor | >= 20x |")
print("|---|---|---|---|---|---|")
for tf in tasks:
    for r in robots:
        run = load_run("speed_%s_%s" % (tf, r))
        if run is None:
            print("| %s | %s | %s | - | - | - |" % (tf, r, failed("speed_%s_%s" % (tf, r))))
            continue
        rtf = run.get("real_time_factor")
        print("| %s | %s | %s | %s | %sx | %s |" %
              (tf, r, num(run.get("sim_time_s")), num(run.get("trial_wall_time_s"), "%.3f"),
               num(rtf, "%.1f"), "yes" if isinstance(rtf, (int, float)) and rtf >= 20 else "NO"))
print()
walls = [(tf, r, load_run("%s_%s_policy" % (tf, r))) for tf in tasks for r in robots]
done = [(tf, r, w) for tf, r, w in walls if w is not None]
total = sum(w.get("wall_time_s", 0) for _, _, w in done)
n_skill = sum(trials for s in skills for tf, _, _ in done if tf == s[2])
print("All policy runs at --threads %d: %d task-file runs x %d trials = %d trials (%d contact-skill"
      " executions: the drawer file holds 2), wall %.1f s summed (%s)%s." %
      (threads, len(done), trials, len(done) * trials, n_skill, total,
       ", ".join("%s/%s %.1f s" % (tf, r, w.get("wall_time_s", 0)) for tf, r, w in done),
       "" if len(done) == len(walls) else "; %d runs FAILED, not counted" % (len(walls) - len(done))))
print()

# --- The pick-and-place demonstrations.
pp_tasks = ["place_on_plate", "shelf_sequence", "throw_away"]
print("### Pick-and-place demonstrations (%d trials, seed %s; no RL agent: pick, bring and place"
      " are the library's classical skills)\n" % (trials, seed))
print("| task file | " + " | ".join(robots) + " | first failures |")
print("|---|" + "---|" * len(robots) + "---|")
for tf in pp_tasks:
    cells, fails = [], []
    for r in robots:
        run = load_run("%s_%s" % (tf, r))
        if run is None:
            cells.append(failed("%s_%s" % (tf, r)))
            continue
        cells.append(num(run.get("success_rate")))
        if run.get("failures"):
            fails.append("%s: %s" % (r, top_failures(run.get("failures"))))
    print("| %s | %s | %s |" % (tf, " | ".join(cells), "; ".join(fails) or "none"))
print()

# --- Hardware independence.
print("### Hardware independence\n")
print("`grep -rnE \"%s\" %s`: hits outside comments must be none.\n" % (hw_pattern, hw_dirs))
hits = [l.rstrip("\n") for l in open(os.path.join(out, "hardware_grep.txt")) if l.strip()]
rx = re.compile(hw_pattern)

def in_comment(line):
    """Whether the first match in a grep line (path:line:text) sits in a comment."""
    text = line.split(":", 2)[2] if line.count(":") >= 2 else line
    m = rx.search(text)
    before = text[:m.start()] if m else text
    s = before.lstrip()
    return ("//" in before or "#" in before or "<!--" in before or s.startswith("*")
            or s.startswith("/*"))

code = [h for h in hits if not in_comment(h)]
print("%d hits: %d in comments, %d outside comments%s" %
      (len(hits), len(hits) - len(code), len(code), ":" if hits else "."))
if hits:
    print("\n```")
    for h in hits:
        print(("  comment  " if h not in code else "  CODE     ") + h)
    print("```")
PY
