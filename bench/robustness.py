#!/usr/bin/python3
"""Robustness table of a skill agent (issue 12): the trained policy and the classical controller on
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

  bench/robustness.py --skill pr_pr [--policy models/policies/pr_pr.h5 | --checkpoint RUN]
                      [--episodes 200] [--threads 2] [--build build] [--json OUT]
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--skill", required=True, choices=sorted(ERRORS))
    ap.add_argument("--env", help="env config (default configs/envs/SKILL.yaml)")
    ap.add_argument("--policy")
    ap.add_argument("--checkpoint")
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--json")
    a = ap.parse_args()
    sa = str(Path(a.build) / "cli" / "skillagent")
    env = a.env or str(ROOT / "configs" / "envs" / f"{a.skill}.yaml")
    policy = (["--checkpoint", a.checkpoint] if a.checkpoint else
              ["--policy", a.policy or str(ROOT / "models" / "policies" / f"{a.skill}.h5")])
    pc1 = a.skill == "pc1_pc1"
    key = "force_rmse_n" if pc1 else "mean_abs_force_n"
    rows = [("default randomisation", [])]
    rows += [(f"error {e:g} deg", ["--error-deg", str(e)]) for e in ERRORS[a.skill]]
    rows += [(label, [x for s in sets for x in ("--set", s)])
             for label, sets in COMMON_PHYSICS + SKILL_PHYSICS[a.skill]]
    out = []
    print(f"{a.skill}: {' '.join(policy)} vs classical, {a.episodes} episodes (seed {a.seed}) each")
    head = (f"{'condition':28s} {'policy':>7s} {'classical':>9s} {'pol ' + key:>20s} "
            f"{'cl ' + key:>19s} {'ratio':>6s}  bar")
    if pc1:
        head += "  settled pol/cl"
    print(head)
    for label, extra in rows:
        p = evaluate(sa, env, policy, extra, a.episodes, a.threads, a.seed)
        c = evaluate(sa, env, ["--controller", "classical"], extra, a.episodes, a.threads, a.seed)
        ratio = p[key] / max(c[key], NOISE_FLOOR_N)
        if c["success_rate"] < 0.95:
            bar = "- (classical < 0.95)"
        else:
            bar = "met" if p["success_rate"] >= 0.95 and ratio <= 1.5 else "MISSED"
        line = (f"{label:28s} {p['success_rate']:7.3f} {c['success_rate']:9.3f} {p[key]:20.3f} "
                f"{c[key]:19.3f} {ratio:6.2f}  {bar}")
        if pc1:
            line += f"  {p.get('settled_rmse_n', float('nan')):.2f}/{c.get('settled_rmse_n', float('nan')):.2f}"
        elif "final_dir_error_deg" in p:
            line += f"  dir {p['final_dir_error_deg']:.1f}/{c['final_dir_error_deg']:.1f} deg"
        print(line, flush=True)
        out.append({"condition": label, "args": extra, "policy": p, "classical": c,
                    "ratio": ratio, "bar": bar})
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    sys.exit(main())
