#!/usr/bin/env python3
"""The Rust bench's Rprop epoch in PyTorch (CPU), for a ratio measured on one machine.

One epoch = forward pass of a (inputs → 20 → 20 → 1) logistic MLP with a logistic output
over the whole batch, the loss ½·Σ(o − t)², backward, and one Rprop step
(torch.optim.Rprop with the same η± = 1.2/0.5, Δ0 = 0.1, Δ ∈ [1e-6, 50]; PyTorch's Rprop
is Rprop− with no weight backtracking, close to the iRprop− of the Rust code). Same
shapes as `cargo bench --bench core`, threads pinned; run it once per float type
(float64 = the Rust reference path, float32 = the Rust f32 kernel).

    python3 benches/rprop_epoch_torch.py [--threads 1] [--dtype float32|float64]

Prints the same rows as the Rust bench: patterns, inputs, ms/epoch, GFLOP/s (the FLOPs
of the three matrix products per layer, counted as in benches/core.rs).
"""
import argparse
import time

import torch


def epoch_flops(rows, sizes):
    total = 0
    for l in range(1, len(sizes)):
        products = 2 if l == 1 else 3
        total += products * 2 * rows * sizes[l - 1] * sizes[l]
    return total


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--dtype", choices=["float32", "float64"], default="float32")
    args = ap.parse_args()
    dtype = getattr(torch, args.dtype)
    torch.set_num_threads(args.threads)
    torch.set_num_interop_threads(1)
    torch.manual_seed(0)
    print(f"torch {torch.__version__}, {torch.get_num_threads()} thread(s), {args.dtype}")
    print(f"{'patterns':>9} {'inputs':>7} {'ms/epoch':>12} {'GFLOP/s':>9}")
    for rows in (1_000, 10_000, 40_000):
        for inputs in (5, 41, 201):
            x = torch.rand(rows, inputs, dtype=dtype) * 2 - 1
            t = torch.rand(rows, 1, dtype=dtype) * 0.9 + 0.05
            net = torch.nn.Sequential(
                torch.nn.Linear(inputs, 20), torch.nn.Sigmoid(),
                torch.nn.Linear(20, 20), torch.nn.Sigmoid(),
                torch.nn.Linear(20, 1), torch.nn.Sigmoid(),
            ).to(dtype)
            for p in net.parameters():
                torch.nn.init.uniform_(p, -0.5, 0.5)
            opt = torch.optim.Rprop(net.parameters(), lr=0.1, etas=(0.5, 1.2), step_sizes=(1e-6, 50.0))

            def epoch():
                opt.zero_grad(set_to_none=False)
                loss = 0.5 * ((net(x) - t) ** 2).sum()
                loss.backward()
                opt.step()

            epoch()
            epochs = max(5, min(300, 2_000_000 // rows))
            start = time.perf_counter()
            for _ in range(epochs):
                epoch()
            secs = (time.perf_counter() - start) / epochs
            gflops = epoch_flops(rows, [inputs, 20, 20, 1]) / secs / 1e9
            print(f"{rows:>9} {inputs:>7} {1e3 * secs:>12.3f} {gflops:>9.2f}")


if __name__ == "__main__":
    main()
