#!/usr/bin/env python3
"""The paper model of scale for MPI data-parallel PPO (docs/training.md, "MPI").

From the parts measured on one process (a run's summary.json and config) it counts the bytes and
the collectives of one iteration at R ranks, and projects the iteration time and the speedup over
an Ethernet link (default 10 GbE: 1.1 GB/s effective, 30 us per message step).

  bench/mpi_scale_model.py runs/X [--ranks 2,8,64,512] [--shards S] [--envs E] [--batch B]

Time of one iteration at R ranks (one thread each):
  rollout  = t_env * ceil(E / R) * T             (t_env: one env step incl. acting, measured)
           + T * allgather(E records)            (one exchange per env step)
  learner  = t_mb * (1 - serial) * ceil(S / R) / S * M   (t_mb: one minibatch, one thread, measured;
           + t_mb0 * serial * M                    the shards split over the ranks; Adam and the
           + M * (alltoallv + allgatherv)          gradient clipping, per parameter, on every rank)
  allgather(n bytes) = a * ceil(log2 R) + n (R - 1) / R / b     (recursive doubling)
  alltoallv          = a * (R - 1) + ...                        (pairwise exchange)
"""
import argparse
import json
import math
import os
import re


def read_config(path):
    """The few keys the model needs from a run folder's resolved config.yaml."""
    text = open(path).read()

    def key(name, default=None):
        m = re.search(r"^\s*%s:\s*([^\s#]+)" % name, text, re.M)
        return m.group(1) if m else default

    hidden = [int(h) for h in re.findall(r"-?\d+", key("hidden", "[64, 64]").strip("[]") or "64")]
    m = re.search(r"hidden:\s*\[([^\]]*)\]", text)
    if m:
        hidden = [int(h) for h in m.group(1).split(",") if h.strip()]
    return {
        "n_envs": int(key("n_envs")),
        "n_steps": int(key("n_steps")),
        "batch": int(key("batch_size")),
        "epochs": int(key("n_epochs")),
        "shards": int(key("grad_shards", "2")),
        "hidden": hidden,
    }


def params(obs, act, hidden):
    """Actor (obs -> hidden -> act) + log_std + critic (obs -> hidden -> 1)."""
    def mlp(i, o):
        n, prev = 0, i
        for h in hidden + [o]:
            n += prev * h + h
            prev = h
        return n
    return mlp(obs, act) + act + mlp(obs, 1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run", help="a 1-rank, 1-thread run folder (summary.json, config.yaml)")
    ap.add_argument("--obs", type=int, required=True, help="observation size")
    ap.add_argument("--act", type=int, required=True, help="action size")
    ap.add_argument("--ranks", default="1,2,8,64,512")
    ap.add_argument("--shards", type=int, help="grad_shards (default: the run's)")
    ap.add_argument("--envs", type=int, help="n_envs (default: the run's)")
    ap.add_argument("--batch", type=int, help="minibatch (default: the run's)")
    ap.add_argument("--serial", type=float, default=0.10,
                    help="share of a minibatch's learner time every rank repeats (Adam, clipping)")
    ap.add_argument("--latency-us", type=float, default=30.0)
    ap.add_argument("--gbps", type=float, default=1.1, help="effective GB/s per link")
    a = ap.parse_args()

    s = json.load(open(os.path.join(a.run, "summary.json")))
    c = read_config(os.path.join(a.run, "config.yaml"))
    E0, T = c["n_envs"], c["n_steps"]
    iters = s["iterations"]
    # Measured on one process: per env step (incl. acting) and per minibatch.
    t_env = s["rollout_s"] / s["total_steps"]
    minibatches0 = (E0 * T // c["batch"]) * c["epochs"]
    t_mb0 = s["learn_s"] / (iters * minibatches0)
    per_sample = t_mb0 / c["batch"]
    E = a.envs or E0
    B = a.batch or c["batch"]
    S = a.shards or c["shards"]
    P = params(a.obs, a.act, c["hidden"])
    rec = a.act + 2 * a.obs + 9  # doubles per env and step (ppo/trainer.cc ExchangeStep)
    M = (E * T // B) * c["epochs"]
    alpha, beta = a.latency_us * 1e-6, a.gbps * 1e9

    def allgather(nbytes, R):
        return 0.0 if R == 1 else alpha * math.ceil(math.log2(R)) + nbytes * (R - 1) / R / beta

    print("measured (1 process): %.1f us per env step, %.2f ms per minibatch of %d (%d shards), "
          "%d parameters" % (t_env * 1e6, t_mb0 * 1e3, c["batch"], c["shards"], P))
    print("model: E=%d envs, T=%d steps, minibatch %d, %d shards, %d minibatches per iteration; "
          "link %.0f us, %.1f GB/s" % (E, T, B, S, M, a.latency_us, a.gbps))
    print("%6s %12s %12s %12s %12s %12s %10s %9s" % (
        "ranks", "rollout_s", "exchange_s", "learner_s", "reduce_s", "iter_s", "MB/iter",
        "speedup"))
    base = None
    for R in [int(r) for r in a.ranks.split(",")]:
        if R > E:
            print("%6d  n_envs %d < ranks: every rank needs an env" % (R, E))
            continue
        t_roll = t_env * math.ceil(E / R) * T
        t_xchg = T * allgather(E * rec * 8, R)
        # The sharded part scales with the minibatch; the part every rank repeats (Adam, norm
        # clipping: per parameter) stays what one measured minibatch spent on it.
        t_shards = per_sample * B * (1 - a.serial)
        t_learn = M * (t_shards * math.ceil(S / R) / S + t_mb0 * a.serial)
        n = (P + 4) * 8
        if R == 1:
            t_red, mb = 0.0, 0.0
        else:
            local = math.ceil(S / R)
            a2a = alpha * (R - 1) + max(local * n * (R - 1) / R, S * n / R) / beta
            t_red = M * (a2a + allgather(n, R))
            mb = (T * E * rec * 8 * (R - 1) / R + M * (local * n + 2 * n)) / 1e6
        it = t_roll + t_xchg + t_learn + t_red
        base = base or it
        print("%6d %12.3f %12.3f %12.3f %12.3f %12.3f %10.1f %8.2fx" % (
            R, t_roll, t_xchg, t_learn, t_red, it, mb, base / it))


if __name__ == "__main__":
    main()
