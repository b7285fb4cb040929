#!/usr/bin/python3
"""The SAC update of src/rl/sac.cpp (Sac::update without hooks) in plain PyTorch, timed.

A reference for bench_sac (issue 16): the same networks, losses, passes and optimiser steps as the
C++ update, on random batches gathered from a random replay buffer of the same shapes, so that the
two timings differ only by how the update is driven (LibTorch from C++ against PyTorch from Python
on the same ATen kernels where Debian's python3-torch and libtorch are the same build).

What one update does, in order, as Sac::update does it:
  - gather a batch (obs, next obs, action, reward, terminated) at uniform random rows of a
    20000-row buffer (obs 69, act 10 by default); alpha = exp(log_alpha), detached
  - under no_grad: the batch's mean reward (.item()), a reparameterised sample of the policy at the
    next observations, both target critics on (next, a'), the target
    r + gamma (1 - done) (min(Q1', Q2') - alpha log pi(a'|s'))
  - critic step: both online critics on (obs, act), mse(Q1, y) + mse(Q2, y), zero_grad, backward,
    Adam step
  - policy step: a reparameterised sample at obs, both online critics on (obs, a) with their
    parameters still requiring grad (the C++ update does not freeze them, so the backward also
    computes critic weight gradients, which the next critic zero_grad discards), loss
    mean(alpha log pi - min(Q1, Q2)), zero_grad, backward, Adam step
  - temperature step: -(log_alpha (log pi.detach() - dim A)).mean(), zero_grad, backward, Adam step
  - Polyak update of the target critics (t <- (1 - tau) t + tau s, parameter by parameter)
  - the metrics read back with .item(): q loss, policy loss, alpha, entropy, mean Q1
Networks: MLPs obs+act -> 256 -> 256 -> 1 (each critic, own input concatenation once per twin
forward) and obs -> 256 -> 256 -> 2 act (policy: mean, log-std clamped to [-5, 2]), ReLU, PyTorch's
default Linear initialisation (LibTorch's is the same); Adam with lr 3e-4, betas (0.9, 0.999),
eps 1e-8; gamma 0.99, tau 0.005, initial alpha 1 (SacConfig's defaults, as bench_sac builds it).
The log-probability is computed with the same expressions as src/nn/networks.cpp.

Differences that remain:
  - Adam: PyTorch 1.13's single-tensor Adam (foreach is off on the CPU) keeps its step count as a
    tensor and increments it per parameter (one extra tiny op per parameter per step, and one
    .item()); LibTorch's keeps an integer. The tensor arithmetic is otherwise the same sequence.
  - zero_grad and step run under PyTorch's record_function profiler scopes (no-ops unless a profiler
    is attached, but they cost Python calls).
  - the batch indices come from torch.randint and the gather is index_select on the buffer's
    tensors; the C++ update draws them with std::mt19937_64 and copies rows in a loop (both are a
    few microseconds against milliseconds).
  - random numbers differ (no bit-identity is claimed; this is a timing reference).

Usage:
  sac_update_reference.py [--batch B] [--threads T] [--updates N] [--warmup W]
      prints: reference_update_ms batch=B threads=T n=N median=... mean=...
  sac_update_reference.py --serve
      reads lines "measure B T N W [KIND]" on stdin; for each, W warm-up then N timed updates of a
      learner of batch B and kind KIND (sac, the default, or ipmdK: IPMD with a reward step every K
      updates; built on first use, kept) at T torch threads, and prints the line above followed
      by " times=t1,t2,..." (ms); prints "ready torch=<version>" first. bench_sac drives it this way.
Exit status 3 with a line "skip: ..." when torch cannot be imported.
bench_sac starts it with MALLOC_MMAP_THRESHOLD_ and MALLOC_TRIM_THRESHOLD_ at 268435456, the glibc
settings train_sac and bench_sac give themselves with mallopt; run by hand, set them the same way
(without them the batch-512 update swings between 24 and 34 ms here, on page faults).
"""

import argparse
import math
import statistics
import sys
import time

try:
    import torch
    import torch.nn.functional as F
except Exception as e:  # noqa: BLE001 -- any import failure means "no reference here"
    print("skip: cannot import torch with %s (%s: %s); Debian's python3-torch provides it"
          % (sys.executable, type(e).__name__, e), flush=True)
    sys.exit(3)

OBS, ACT, HIDDEN, BUFFER_ROWS = 69, 10, 256, 20000
GAMMA, TAU, LR, INIT_ALPHA = 0.99, 0.005, 3e-4, 1.0


def mlp(inp, out):
    return torch.nn.Sequential(torch.nn.Linear(inp, HIDDEN), torch.nn.ReLU(),
                               torch.nn.Linear(HIDDEN, HIDDEN), torch.nn.ReLU(),
                               torch.nn.Linear(HIDDEN, out))


class Policy(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.trunk = mlp(OBS, 2 * ACT)

    def forward(self, obs):
        mean, log_std = self.trunk(obs).chunk(2, -1)
        return mean, torch.clamp(log_std, -5.0, 2.0)

    def sample(self, obs):
        mean, log_std = self.forward(obs)
        u = mean + torch.exp(log_std) * torch.randn_like(mean)
        z = (u - mean) * torch.exp(-log_std)
        gauss = -0.5 * z.pow(2) - log_std - 0.5 * math.log(2.0 * math.pi)
        log_det = 2.0 * (math.log(2.0) - u - F.softplus(-2.0 * u))
        return torch.tanh(u), (gauss - log_det).sum(-1, keepdim=True)


class TwinQ(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.q1 = mlp(OBS + ACT, 1)
        self.q2 = mlp(OBS + ACT, 1)

    def forward(self, obs, act):
        x = torch.cat([obs, act], -1)
        return self.q1(x), self.q2(x)


class Sac:
    def __init__(self, batch):
        self.batch = batch
        self.policy, self.critic, self.target = Policy(), TwinQ(), TwinQ()
        self.target.load_state_dict(self.critic.state_dict())
        for p in self.target.parameters():
            p.requires_grad_(False)
        self.log_alpha = torch.full((1,), math.log(INIT_ALPHA), requires_grad=True)
        self.policy_opt = torch.optim.Adam(self.policy.parameters(), lr=LR)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=LR)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=LR)
        # the buffer bench_sac fills: normal observations and rewards, tanh-normal actions, no terminal
        self.b_obs = torch.randn(BUFFER_ROWS, OBS)
        self.b_next = torch.randn(BUFFER_ROWS, OBS)
        self.b_act = torch.tanh(torch.randn(BUFFER_ROWS, ACT))
        self.b_rew = torch.randn(BUFFER_ROWS, 1)
        self.b_done = torch.zeros(BUFFER_ROWS, 1)

    def update(self):
        idx = torch.randint(0, BUFFER_ROWS, (self.batch,))
        obs, nxt, act = self.b_obs[idx], self.b_next[idx], self.b_act[idx]
        rew, done = self.b_rew[idx], self.b_done[idx]
        alpha = self.log_alpha.exp().detach()

        # critics: soft Bellman target with the twin minimum
        with torch.no_grad():
            rew = self.learned_reward(obs, act, rew)
            reward_mean = rew.mean().item()
            next_a, next_logp = self.policy.sample(nxt)
            t1, t2 = self.target(nxt, next_a)
            bootstrap = (1.0 - done) * (torch.min(t1, t2) - alpha * next_logp)
            target = self.td_target(rew, bootstrap)
        q1, q2 = self.critic(obs, act)
        q_loss = F.mse_loss(q1, target) + F.mse_loss(q2, target)
        self.critic_opt.zero_grad()
        q_loss.backward()
        self.critic_opt.step()

        # policy: maximise the soft value (critic parameters keep requires_grad, as in sac.cpp)
        a, logp = self.policy.sample(obs)
        p1, p2 = self.critic(obs, a)
        policy_loss = (alpha * logp - torch.min(p1, p2)).mean()
        self.policy_opt.zero_grad()
        policy_loss.backward()
        self.policy_opt.step()

        # temperature: match the target entropy -dim(A)
        alpha_loss = -(self.log_alpha * (logp.detach() - float(ACT))).mean()
        self.alpha_opt.zero_grad()
        alpha_loss.backward()
        self.alpha_opt.step()

        with torch.no_grad():
            for t, s in zip(self.target.parameters(), self.critic.parameters()):
                t.mul_(1.0 - TAU).add_(s, alpha=TAU)
        self.after_update(obs, act)
        return (q_loss.item(), policy_loss.item(), self.log_alpha.exp().item(), -logp.mean().item(),
                q1.mean().item(), reward_mean)


    # what IPMD (Ipmd below) changes; SAC: the buffer's rewards, the discounted target, nothing after
    def learned_reward(self, obs, act, rew):
        return rew

    def td_target(self, rew, bootstrap):
        return rew + GAMMA * bootstrap

    def after_update(self, obs, act):
        pass


class Ipmd(Sac):
    """IPMD's update as src/rl/ipmd.cpp's hooks make it with IpmdConfig's defaults: r_theta (an MLP
    obs+act -> 256 -> 256 -> 1, ReLU) replaces the buffer's rewards under no_grad, the average-reward
    target r - rho + (1 - done) v' with rho the batch mean (.item()), and every `every` updates a
    reward step on the batch and 512 expert transitions: mean r(agent) - mean r(expert)
    + 0.05 sqrt(mean r^2 over both), Adam lr 3e-4, with the loss read back (.item())."""

    def __init__(self, batch, every):
        super().__init__(batch)
        self.every, self.calls = every, 0
        self.reward = mlp(OBS + ACT, 1)
        self.reward_opt = torch.optim.Adam(self.reward.parameters(), lr=LR)
        self.e_obs = torch.randn(BUFFER_ROWS, OBS)
        self.e_act = torch.tanh(torch.randn(BUFFER_ROWS, ACT))
        self.rho = 0.0

    def learned_reward(self, obs, act, rew):
        r = self.reward(torch.cat([obs, act], -1))
        self.rho = r.mean().item()
        return r

    def td_target(self, rew, bootstrap):
        return rew - self.rho + bootstrap

    def after_update(self, obs, act):
        self.calls += 1
        if self.calls % self.every != 0:
            return
        idx = torch.randint(0, BUFFER_ROWS, (512,))
        r_agent = self.reward(torch.cat([obs[:512], act[:512]], -1))
        r_expert = self.reward(torch.cat([self.e_obs[idx], self.e_act[idx]], -1))
        penalty = torch.cat([r_agent, r_expert], 0).pow(2).mean().sqrt()
        loss = r_agent.mean() - r_expert.mean() + 0.05 * penalty
        loss.item()
        self.reward_opt.zero_grad()
        loss.backward()
        self.reward_opt.step()


def measure(learner, threads, n, warmup):
    torch.set_num_threads(threads)
    for _ in range(warmup):
        learner.update()
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        learner.update()
        times.append((time.perf_counter() - t0) * 1e3)
    return times


def line(batch, threads, times):
    return "reference_update_ms batch=%d threads=%d n=%d median=%.4f mean=%.4f" % (
        batch, threads, len(times), statistics.median(times), statistics.fmean(times))


def serve():
    torch.manual_seed(0)
    learners = {}
    print("ready torch=%s" % torch.__version__, flush=True)
    for request in sys.stdin:
        parts = request.split()
        if not parts:
            continue
        if parts[0] != "measure" or len(parts) not in (5, 6):
            print("error: expected 'measure BATCH THREADS N WARMUP [sac|ipmdK]', got %r" % request.strip(),
                  flush=True)
            continue
        batch, threads, n, warmup = (int(p) for p in parts[1:5])
        kind = parts[5] if len(parts) == 6 else "sac"
        if (batch, kind) not in learners:
            learners[(batch, kind)] = Sac(batch) if kind == "sac" else Ipmd(batch, int(kind[4:]))
        times = measure(learners[(batch, kind)], threads, n, warmup)
        print(line(batch, threads, times) + " times=" + ",".join("%.4f" % t for t in times), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--batch", type=int, default=512)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--updates", type=int, default=200)
    ap.add_argument("--warmup", type=int, default=10)
    ap.add_argument("--serve", action="store_true", help="take 'measure B T N W' requests on stdin (bench_sac)")
    args = ap.parse_args()
    if args.serve:
        serve()
        return
    torch.manual_seed(0)
    print(line(args.batch, args.threads, measure(Sac(args.batch), args.threads, args.updates, args.warmup)),
          flush=True)


if __name__ == "__main__":
    main()
