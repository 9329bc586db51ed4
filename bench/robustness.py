#!/usr/bin/python3
"""Robustness table of a skill agent: the trained policy and the classical controller on
the same episodes, beyond the default randomisation, in two sweeps:

- demonstration error: the error angle fixed at values up to 1.7x the env config's range
  (PR-PR, RV-RV to 25.5 deg; PC1-PC1 to 17 deg);
- physics a robot presents: hand-coupling stiffness (x0.25 to x4 of the 5 kN/m weld), contact
  stiffness and friction, and the scene's geometry (drawer clearance; door radius and hinge
  damping), each with the rest of the randomisation as configured.

A row meets the bar when the classical controller fails it (success < 0.95) or the policy succeeds
in >= 0.95 with its force figure (mean |f|; PC1-PC1 force RMSE) within 1.5x the classical one (or
of the 0.5 N noise floor, if the classical figure is below it: at a perfect demonstration the
classical law touches nothing).
A benchmark, not a test.

  bench/robustness.py --skill pr_pr [--policy models/policies/pr_pr.h5 | --checkpoint RUN ...]
                      [--episodes 200] [--threads 2] [--build build] [--json OUT]
--checkpoint and --policy repeat (e.g. the seeds 1-3 of bench/train_all.sh): the classical
controller runs once per row, each policy beside it; the row meets the bar when all of them do.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# (label, eval arguments); the default-randomisation row comes first.
ERRORS = {"pr_pr": [0, 10, 15, 20, 22.5, 25.5, 30], "rv_rv": [0, 10, 15, 20, 22.5, 25.5, 30],
          "pc1_pc1": [0, 5, 10, 12.5, 15, 17, 20]}
# Forces below the observation's noise floor are invisible to every controller and to the skill's
# conditions: the force bar compares against max(classical, NOISE_FLOOR_N).
NOISE_FLOOR_N = 0.5
COMMON_PHYSICS = [
    ("hand k x0.25 (1.25 kN/m)", ["randomisation.hand_stiffness_scale=0.25"]),
    ("hand k x0.5 (2.5 kN/m)", ["randomisation.hand_stiffness_scale=0.5"]),
    ("hand k x2 (10 kN/m)", ["randomisation.hand_stiffness_scale=2"]),
    ("hand k x4 (20 kN/m)", ["randomisation.hand_stiffness_scale=4"]),
    ("contact k [3, 10] kN/m", ["contact.stiffness_n_per_m=[3000, 10000]"]),
    ("contact k [30, 100] kN/m", ["contact.stiffness_n_per_m=[30000, 100000]"]),
]
# Sliding friction: the drawer's rails and the wipe's board (RV-RV's grasp is a weld).
FRICTION = [
    ("friction [0.05, 0.2]", ["contact.friction=[0.05, 0.2]"]),
    ("friction [0.4, 0.8]", ["contact.friction=[0.4, 0.8]"]),
]
SKILL_PHYSICS = {
    # Not the channel's (PR-PR) or surface's (PC1-PC1) tilt beyond its range: on a robot the agent's
    # frame is the demonstration's (executor/), so only the error between the two matters, and the
    # error rows sweep that.
    "pr_pr": FRICTION + [("clearance [1, 3] mm", ["randomisation.clearance_m=[0.001, 0.003]"])],
    "rv_rv": [("door radius [0.25, 0.4] m", ["randomisation.radius_m=[0.25, 0.4]"]),
              ("door radius [0.6, 0.9] m", ["randomisation.radius_m=[0.6, 0.9]"]),
              ("hinge damping [2, 8] N m s", ["randomisation.hinge_damping_nms=[2, 8]"]),
              ("hinge tilt [15, 25] deg", ["randomisation.hinge_tilt_deg=[15, 25]"])],
    "pc1_pc1": FRICTION + [("initial force [0, 1] N", ["randomisation.initial_force_n=[0, 1]"])],
}


def evaluate(sa, env, who, extra, episodes, threads, seed):
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        cmd = [sa, "eval", "--env", env, *who, "--episodes", str(episodes), "--threads",
               str(threads), "--seed", str(seed), "--json", f.name, *extra]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       env=dict(os.environ, OMP_WAIT_POLICY="passive"))
        return json.loads(Path(f.name).read_text())


def policy_args(a):
    """One eval argument list per policy: each --checkpoint, each --policy, or the committed one."""
    if a.checkpoint or a.policy:
        return ([["--checkpoint", c] for c in a.checkpoint or []] +
                [["--policy", p] for p in a.policy or []])
    return [["--policy", str(ROOT / "models" / "policies" / f"{a.skill}.h5")]]


def row_bar(p, c, key):
    """'met', 'MISSED' or '- (classical < 0.95)' for one policy on one condition."""
    if c["success_rate"] < 0.95:
        return "- (classical < 0.95)"
    ratio = p[key] / max(c[key], NOISE_FLOOR_N)
    return "met" if p["success_rate"] >= 0.95 and ratio <= 1.5 else "MISSED"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--skill", required=True, choices=sorted(ERRORS))
    ap.add_argument("--env", help="env config (default configs/envs/SKILL.yaml)")
    ap.add_argument("--policy", action="append", help="policy file (repeat for several)")
    ap.add_argument("--checkpoint", action="append", help="run folder or checkpoint (repeatable)")
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--json")
    a = ap.parse_args()
    sa = str(Path(a.build) / "cli" / "skillagent")
    env = a.env or str(ROOT / "configs" / "envs" / f"{a.skill}.yaml")
    policies = policy_args(a)
    pc1 = a.skill == "pc1_pc1"
    key = "force_rmse_n" if pc1 else "mean_abs_force_n"
    rows = [("default randomisation", [])]
    rows += [(f"error {e:g} deg", ["--error-deg", str(e)]) for e in ERRORS[a.skill]]
    rows += [(label, [x for s in sets for x in ("--set", s)])
             for label, sets in COMMON_PHYSICS + SKILL_PHYSICS[a.skill]]
    out = []
    print(f"{a.skill}: {len(policies)} polic{'y' if len(policies) == 1 else 'ies'} vs classical, "
          f"{a.episodes} episodes (seed {a.seed}) per row")
    for i, p in enumerate(policies):
        print(f"  p{i + 1}: {' '.join(p)}")
    # Per policy: success, force figure, ratio to classical; then the classical figures; the row
    # meets the bar when every policy meets it.
    head = f"{'condition':28s}"
    for i in range(len(policies)):
        head += f" {'p%d succ' % (i + 1):>7s} {key.split('_')[-2] if pc1 else 'mean|f|':>7s} {'ratio':>5s}"
    head += f" {'cl succ':>7s} {'cl':>7s}  bar"
    head += "  settled pol/cl N" if pc1 else "  dir pol/cl deg"
    print(head)
    for label, extra in rows:
        c = evaluate(sa, env, ["--controller", "classical"], extra, a.episodes, a.threads, a.seed)
        ps = [evaluate(sa, env, p, extra, a.episodes, a.threads, a.seed) for p in policies]
        bars = [row_bar(p, c, key) for p in ps]
        bar = bars[0] if c["success_rate"] < 0.95 else (
            "met" if all(b == "met" for b in bars) else f"MISSED ({bars.count('MISSED')}/{len(bars)})")
        line = f"{label:28s}"
        for p in ps:
            line += (f" {p['success_rate']:7.3f} {p[key]:7.3f} "
                     f"{p[key] / max(c[key], NOISE_FLOOR_N):5.2f}")
        line += f" {c['success_rate']:7.3f} {c[key]:7.3f}  {bar}"
        fig = "settled_rmse_n" if pc1 else "final_dir_error_deg"
        if fig in c:
            line += "  " + "/".join(f"{p.get(fig, float('nan')):.2f}" for p in ps)
            line += f" / {c.get(fig, float('nan')):.2f}"
        print(line, flush=True)
        out.append({"condition": label, "args": extra, "policies": ps, "classical": c,
                    "ratios": [p[key] / max(c[key], NOISE_FLOOR_N) for p in ps], "bar": bar})
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    sys.exit(main())
