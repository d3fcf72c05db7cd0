#!/usr/bin/python3
"""The same SpeedNet (lstm_lp) and LateralNet as nets/net_spec.h default_spec(), in PyTorch,
timed the same way as nets_bench: batch-1 streaming inference p50/p99 and one training step
(Adam, MSE + lambda_p * Lp + lambda_reg * L2) on a [batch, window] window, and the end-to-end
phase's step (nets/phase_e2e.h): e2e_accum micro-batches of e2e_batch windows, each a gradient-free
burn-in of e2e_burn_in frames (one trunk call over all burn-in frames, the LSTM per window) then
e2e_window frames with gradient from that state, one Adam step. Used by compare.sh.
"""
import argparse
import json
import time

import torch
import torch.nn as nn

SPEED_CONVS = [(16, 7, 3), (24, 5, 2), (32, 5, 2), (48, 3, 2), (48, 3, 1), (48, 3, 1), (48, 3, 1)]
LATERAL_CONVS = [(12, 7, 3), (16, 5, 2), (24, 5, 2), (32, 3, 2), (32, 3, 1)]


def trunk(convs):
    layers, c = [], 3
    for out, k, s in convs:
        layers += [nn.Conv2d(c, out, kernel_size=k, stride=s), nn.ReLU()]
        c = out
    return nn.Sequential(*layers)


def flat_size(t):
    with torch.no_grad():
        return t(torch.zeros(1, 3, 240, 300)).numel()


class SpeedNet(nn.Module):
    def __init__(self, vanilla=False):
        super().__init__()
        self.vanilla = vanilla
        self.trunk = trunk(SPEED_CONVS)
        self.fc1 = nn.Linear(flat_size(self.trunk), 100)
        self.fc2 = nn.Linear(100, 50)
        if vanilla:
            self.fc_temporal = nn.Linear(50, 32)
        else:
            self.lstm = nn.LSTM(50, 32, batch_first=True)
        self.out = nn.Linear(32, 1)

    def forward(self, x, state=None):
        b, t = x.shape[:2]
        f = self.trunk(x.flatten(0, 1)).flatten(1)
        f = torch.relu(self.fc2(torch.relu(self.fc1(f))))
        if self.vanilla:
            f, state = torch.relu(self.fc_temporal(f)), None
        else:
            f, state = self.lstm(f.view(b, t, -1), state)
        y = self.out(f).view(b, t)  # linear in training, ReLU at inference (nets/speed_net.h)
        return (y if self.training else torch.relu(y)), state


class LateralNet(nn.Module):
    def __init__(self):
        super().__init__()
        self.trunk = trunk(LATERAL_CONVS)
        self.head = nn.Sequential(nn.Linear(flat_size(self.trunk), 64), nn.ReLU(), nn.Linear(64, 1))

    def forward(self, x):
        return self.head(self.trunk(x).flatten(1)).squeeze(1)


def pct(v, p):
    v = sorted(v)
    return v[int(p * (len(v) - 1))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--iters", type=int, default=300)
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--batch", type=int, default=32)
    ap.add_argument("--window", type=int, default=1)
    ap.add_argument("--train-arch", default="vanilla", choices=["vanilla", "lstm", "lstm_lp"])
    ap.add_argument("--e2e-steps", type=int, default=10)
    ap.add_argument("--e2e-window", type=int, default=8)
    ap.add_argument("--e2e-burn-in", type=int, default=24)
    ap.add_argument("--e2e-batch", type=int, default=4)
    ap.add_argument("--e2e-accum", type=int, default=2)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    speed, lateral = SpeedNet().eval(), LateralNet().eval()
    frame = torch.randn(1, 1, 3, 240, 300)
    ts, tl = [], []
    with torch.no_grad():
        state = None
        for i in range(a.iters + 20):
            t0 = time.perf_counter()
            y, state = speed(frame, state)
            y.item()
            t1 = time.perf_counter()
            lateral(frame[0]).item()
            t2 = time.perf_counter()
            if i >= 20:
                ts.append(1e3 * (t1 - t0))
                tl.append(1e3 * (t2 - t1))
    both = [x + y for x, y in zip(ts, tl)]
    print(f"threads {a.threads}, batch-1 inference over {a.iters} frames (ms):")
    for name, v in (("SpeedNet", ts), ("LateralNet", tl), ("both", both)):
        print(f"  {name:<18} p50 {pct(v, .5):6.2f}  p99 {pct(v, .99):6.2f}")

    speed = SpeedNet(vanilla=a.train_arch == "vanilla").train()
    lambda_p = 5.0 if a.train_arch == "lstm_lp" else 0.0
    opt = torch.optim.Adam(speed.parameters(), lr=1e-3)
    x = torch.randn(a.batch, a.window, 3, 240, 300)
    lab = torch.rand(a.batch, a.window)
    state = None

    def step(state):
        opt.zero_grad()
        pred, nxt = speed(x, state)
        d = (lab[:, 1:] - lab[:, :-1]) - (pred[:, 1:] - pred[:, :-1])
        l2 = sum((p ** 2).sum() for n, p in speed.named_parameters() if n.rsplit(".", 1)[-1].startswith("weight"))
        loss = nn.functional.mse_loss(pred, lab) + 1e-6 * l2
        if lambda_p > 0:
            loss = loss + lambda_p * (d ** 2).mean()
        loss.backward()
        opt.step()
        return None if nxt is None else tuple(s.detach() for s in nxt)

    state = step(state)
    t0 = time.perf_counter()
    for _ in range(a.steps):
        state = step(state)
    s = time.perf_counter() - t0
    fps = a.steps * a.batch * a.window / s
    print(f"training ({a.train_arch}, batch {a.batch} x window {a.window}, {a.steps} steps): {fps:.0f} frames/s "
          f"({1e3 * s / a.steps:.1f} ms/step)")
    e2e_fps = 0.0
    if a.e2e_steps > 0:
        e2e = SpeedNet().train()
        eopt = torch.optim.Adam(e2e.parameters(), lr=1e-4)
        burn = torch.randn(a.e2e_batch * a.e2e_burn_in, 3, 240, 300)
        ex = torch.randn(a.e2e_batch, a.e2e_window, 3, 240, 300)
        ey = torch.rand(a.e2e_batch, a.e2e_window)

        def burn_in_state():
            with torch.no_grad():
                f = e2e.trunk(burn).flatten(1)
                f = torch.relu(e2e.fc2(torch.relu(e2e.fc1(f))))
                hs, cs = [], []
                for b in range(a.e2e_batch):
                    _, (h, c) = e2e.lstm(f[b * a.e2e_burn_in:(b + 1) * a.e2e_burn_in].unsqueeze(0))
                    hs.append(h)
                    cs.append(c)
                return torch.cat(hs, 1), torch.cat(cs, 1)

        def e2e_step():
            eopt.zero_grad()
            for _ in range(a.e2e_accum):
                state = burn_in_state()
                pred, _ = e2e(ex, state)
                d = (ey[:, 1:] - ey[:, :-1]) - (pred[:, 1:] - pred[:, :-1])
                l2 = sum((p ** 2).sum() for n, p in e2e.named_parameters() if n.rsplit(".", 1)[-1].startswith("weight"))
                loss = nn.functional.mse_loss(pred, ey) + 5.0 * (d ** 2).mean() + 1e-6 * l2
                (loss / a.e2e_accum).backward()
            eopt.step()

        e2e_step()
        t0 = time.perf_counter()
        for _ in range(a.e2e_steps):
            e2e_step()
        s = time.perf_counter() - t0
        e2e_fps = a.e2e_steps * a.e2e_batch * a.e2e_window * a.e2e_accum / s
        print(f"e2e training (lstm_lp, {a.e2e_accum} x {a.e2e_batch} windows of {a.e2e_window} frames after a "
              f"{a.e2e_burn_in}-frame burn-in, {a.e2e_steps} steps): {e2e_fps:.1f} frames/s ({1e3 * s / a.e2e_steps:.1f} ms/step)")
    print(json.dumps({"speednet_p50_ms": round(pct(ts, .5), 3), "speednet_p99_ms": round(pct(ts, .99), 3),
                      "both_p50_ms": round(pct(both, .5), 3), "both_p99_ms": round(pct(both, .99), 3),
                      "train_frames_per_s": round(fps, 1), "e2e_frames_per_s": round(e2e_fps, 1)}))

if __name__ == "__main__":
    main()
