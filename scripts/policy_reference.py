#!/usr/bin/python3
"""Independent reference implementation of skillagents policy files (docs/policy-format.md).

Loads a policy file with h5py and numpy only (no skillagents code), checks its header, whole-file
CRC-32 and weights CRC-32, recomputes the embedded reference set, and optionally compares the
actions of a C++ run on more observations:

  /usr/bin/python3 scripts/policy_reference.py policies/pr_pr.h5
  /usr/bin/python3 scripts/policy_reference.py FILE.h5 --obs obs.f64 --actions actions.f64

--obs/--actions are raw little-endian float64 files (n x obs_dim and n x act_dim, row-major).
Exit 0 when everything agrees within --rtol (default 1e-5, relative, with an absolute floor of
--atol), 1 on a mismatch, 2 on a bad file.
"""
import argparse
import json
import sys
import zlib

import h5py
import numpy as np

USER_BLOCK = 512
MAGIC = b"SKILLAGENTS-POLICY\n"


def fail(msg, code=2):
    print("error: " + msg, file=sys.stderr)
    sys.exit(code)


def check_header(path):
    with open(path, "rb") as f:
        image = f.read()
    if not image.startswith(MAGIC):
        fail(f"{path}: not a skillagents policy file")
    fields = {}
    for line in image[len(MAGIC):USER_BLOCK].split(b"\0", 1)[0].decode().splitlines()[:3]:
        key, _, value = line.partition(": ")
        fields[key] = value
    if int(fields["format_version"]) > 1:
        fail(f"{path}: format version {fields['format_version']} is newer than this script")
    if int(fields["file_size"]) != len(image):
        fail(f"{path}: size {len(image)} != header {fields['file_size']}")
    crc = zlib.crc32(image[USER_BLOCK:]) & 0xFFFFFFFF
    if crc != int(fields["file_crc32"], 16):
        fail(f"{path}: file CRC-32 {crc:#010x} != header {fields['file_crc32']}")


def text(v):
    return v.decode() if isinstance(v, (bytes, np.bytes_)) else str(v)


class Policy:
    def __init__(self, path):
        check_header(path)
        with h5py.File(path, "r") as f:
            a = f.attrs
            if text(a["format"]) != "skillagents-policy":
                fail(f"{path}: attribute 'format' is {text(a['format'])!r}")
            if int(a["format_version"]) > 1:
                fail(f"{path}: format_version {int(a['format_version'])} is from the future")
            if text(a["activation"]) != "tanh":
                fail(f"{path}: unknown activation {text(a['activation'])!r}")
            self.skill = text(a["skill"])
            n = int(a["num_layers"])
            self.kernels = [f[f"actor/layer_{i}/kernel"][()] for i in range(n)]  # [in, out]
            self.biases = [f[f"actor/layer_{i}/bias"][()] for i in range(n)]
            obs = f["obs"]
            self.normalize = int(obs.attrs["normalize"]) != 0
            self.clip = float(obs.attrs["clip"])
            self.eps = float(obs.attrs["epsilon"])
            self.mean = obs["mean"][()]
            self.var = obs["var"][()]
            act = f["action"]
            self.scale, self.offset = act["scale"][()], act["offset"][()]
            self.low, self.high = act["low"][()], act["high"][()]
            self.log_std = act["log_std"][()]
            self.ref_obs = f["reference/obs"][()]
            self.ref_mu = f["reference/actor_output"][()]
            self.ref_action = f["reference/action"][()]
            crc = 0
            for k, b in zip(self.kernels, self.biases):
                crc = zlib.crc32(k.astype("<f8").tobytes(), crc)
                crc = zlib.crc32(b.astype("<f8").tobytes(), crc)
            for v in (self.mean, self.var, np.array([self.clip, self.eps]), self.scale,
                      self.offset, self.low, self.high, self.log_std):
                crc = zlib.crc32(np.asarray(v).astype("<f8").tobytes(), crc)
            if crc != int(a["weights_crc32"]):
                fail(f"{path}: weights CRC-32 {crc:#010x} != stored {int(a['weights_crc32']):#010x}")
        self.obs_dim = self.kernels[0].shape[0]
        self.act_dim = self.kernels[-1].shape[1]

    def actor_output(self, obs):
        x = np.asarray(obs, dtype=np.float64)
        if self.normalize:
            x = np.clip((x - self.mean) / np.sqrt(self.var + self.eps), -self.clip, self.clip)
        for i, (k, b) in enumerate(zip(self.kernels, self.biases)):
            x = x @ k + b
            if i + 1 < len(self.kernels):
                x = np.tanh(x)
        return x

    def action(self, obs):
        mu = self.actor_output(obs)
        return np.clip(self.offset + self.scale * mu, self.low, self.high)


def compare(name, got, want, rtol, atol):
    err = np.abs(got - want) / np.maximum(np.abs(want), atol / rtol)
    worst = float(err.max()) if err.size else 0.0
    ok = worst <= rtol
    print(f"{name}: {want.shape[0]} rows, max relative error {worst:.3g} "
          f"({'ok' if ok else 'MISMATCH'}, rtol {rtol:g})")
    return ok, worst


def bench_torch(pol, calls):
    """Median and p99 of one batch-1 forward (normalisation, MLP, clip) in PyTorch, 1 thread."""
    import time
    import torch
    torch.set_num_threads(1)
    layers = []
    for i, (k, b) in enumerate(zip(pol.kernels, pol.biases)):
        lin = torch.nn.Linear(k.shape[0], k.shape[1]).double()
        with torch.no_grad():
            lin.weight.copy_(torch.from_numpy(k.T.copy()))
            lin.bias.copy_(torch.from_numpy(b))
        layers.append(lin)
        if i + 1 < len(pol.kernels):
            layers.append(torch.nn.Tanh())
    net = torch.nn.Sequential(*layers).eval()
    mean = torch.from_numpy(pol.mean)
    std = torch.from_numpy(np.sqrt(pol.var + pol.eps))
    low, high = torch.from_numpy(pol.low), torch.from_numpy(pol.high)
    obs = [torch.from_numpy(o.copy()).unsqueeze(0) for o in pol.ref_obs]
    times = []
    with torch.no_grad():
        for i in range(calls + 1000):
            x = obs[i % len(obs)]
            t0 = time.perf_counter_ns()
            z = torch.clamp((x - mean) / std, -pol.clip, pol.clip)
            a = torch.max(torch.min(net(z), high), low)
            t1 = time.perf_counter_ns()
            if i >= 1000:
                times.append(t1 - t0)
    times.sort()
    print(f"torch_median_ns {times[len(times) // 2]} p99_ns {times[int(0.99 * (len(times) - 1))]}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("policy")
    p.add_argument("--obs", help="raw float64 observations (n x obs_dim)")
    p.add_argument("--actions", help="raw float64 actions computed by the C++ runtime")
    p.add_argument("--rtol", type=float, default=1e-5)
    p.add_argument("--atol", type=float, default=1e-9)
    p.add_argument("--json", help="write results as JSON to FILE")
    p.add_argument("--bench-torch", type=int, metavar="CALLS",
                   help="time PyTorch's batch-1 forward of the same network (needs torch) and "
                        "print 'torch_median_ns X p99_ns Y'")
    a = p.parse_args()
    if a.bench_torch:
        bench_torch(Policy(a.policy), a.bench_torch)
        return
    try:
        pol = Policy(a.policy)
    except (OSError, KeyError) as e:
        fail(f"{a.policy}: {e}")
    results = {"policy": a.policy, "skill": pol.skill}
    ok1, w1 = compare("reference actor_output", pol.actor_output(pol.ref_obs), pol.ref_mu,
                      a.rtol, a.atol)
    ok2, w2 = compare("reference action", pol.action(pol.ref_obs), pol.ref_action, a.rtol, a.atol)
    ok = ok1 and ok2
    results["reference_max_rel_error"] = max(w1, w2)
    if a.obs:
        obs = np.fromfile(a.obs, dtype="<f8").reshape(-1, pol.obs_dim)
        act = np.fromfile(a.actions, dtype="<f8").reshape(-1, pol.act_dim)
        if obs.shape[0] != act.shape[0]:
            fail(f"{a.obs} has {obs.shape[0]} rows but {a.actions} has {act.shape[0]}")
        ok3, w3 = compare("runtime actions", pol.action(obs), act, a.rtol, a.atol)
        ok = ok and ok3
        results["runtime_rows"] = int(obs.shape[0])
        results["runtime_max_rel_error"] = w3
    results["ok"] = ok
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=2)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
