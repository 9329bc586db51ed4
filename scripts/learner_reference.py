#!/usr/bin/python3
"""The PPO update `skillagent bench learner` times, in PyTorch, for a side-by-side ratio.

Per minibatch, as SB3's PPO.train() and ppo/learner.h: a Gaussian actor (tanh MLP + state-free
log-std) and a tanh MLP critic, the clipped surrogate with normalised advantages, the value loss,
the entropy bonus, backward, gradient-norm clipping to 0.5 and an Adam step at 3e-4; one thread,
float32 by default (SB3's, PyTorch's fast path, and the C++ learner's float32 kernels,
ppo.learner_precision: float32); --dtype float64 beside the C++ float64 learner (the trainer's
default). Prints 'torch_sample_epochs_per_s MEDIAN'. Needs Debian's python3-torch (a benchmark
dependency only, never a build or test one).

  /usr/bin/python3 scripts/learner_reference.py --obs 10 --act 3 --hidden 64,64 --batch 256 \
      --samples 8192 --epochs 10 --repeats 3
"""
import argparse
import time

import torch


def mlp(sizes):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(torch.nn.Tanh())
    return torch.nn.Sequential(*layers)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--obs", type=int, default=10)
    p.add_argument("--act", type=int, default=3)
    p.add_argument("--hidden", default="64,64")
    p.add_argument("--batch", type=int, default=256)
    p.add_argument("--samples", type=int, default=8192)
    p.add_argument("--epochs", type=int, default=10)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--dtype", choices=["float32", "float64"], default="float32")
    a = p.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    dtype = getattr(torch, a.dtype)
    hidden = [int(h) for h in a.hidden.split(",") if h]
    actor = mlp([a.obs, *hidden, a.act]).to(dtype)
    critic = mlp([a.obs, *hidden, 1]).to(dtype)
    log_std = torch.nn.Parameter(torch.zeros(a.act, dtype=dtype))
    params = list(actor.parameters()) + list(critic.parameters()) + [log_std]
    opt = torch.optim.Adam(params, lr=3e-4, eps=1e-5)
    n = a.samples
    obs = torch.randn(n, a.obs, dtype=dtype)
    act = torch.randn(n, a.act, dtype=dtype)
    old_logp = -a.act * 1.42 + 0.1 * torch.randn(n, dtype=dtype)
    adv_all = torch.randn(n, dtype=dtype)
    ret = torch.randn(n, dtype=dtype)
    half_log_2pi = 0.5 * torch.log(torch.tensor(2 * torch.pi, dtype=dtype))

    def update():
        count = 0
        for _ in range(a.epochs):
            perm = torch.randperm(n)
            for lo in range(0, n - a.batch + 1, a.batch):
                idx = perm[lo:lo + a.batch]
                o, u = obs[idx], act[idx]
                adv = adv_all[idx]
                adv = (adv - adv.mean()) / (adv.std() + 1e-8)
                mu = actor(o)
                logp = (-0.5 * ((u - mu) / log_std.exp()) ** 2 - log_std - half_log_2pi).sum(1)
                ratio = torch.exp(logp - old_logp[idx])
                pg = -torch.min(adv * ratio, adv * ratio.clamp(0.8, 1.2)).mean()
                v = critic(o).squeeze(1)
                vloss = ((v - ret[idx]) ** 2).mean()
                entropy = (0.5 + half_log_2pi + log_std).sum()
                loss = pg - 0.0 * entropy + 0.5 * vloss
                opt.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(params, 0.5)
                opt.step()
                count += a.batch
        return count

    update()  # warm-up
    rates = []
    for _ in range(a.repeats):
        t0 = time.perf_counter()
        c = update()
        rates.append(c / (time.perf_counter() - t0))
    rates.sort()
    print(f"torch_sample_epochs_per_s {rates[len(rates) // 2]:.1f}")


if __name__ == "__main__":
    main()
