"""An independent figure for `esfq reservoir --memory-capacity` (issue 19).

The same reservoir weights (from `esfq reservoir --config C --save-weights W.json`) run
in ReservoirPy 0.4 (its `Reservoir` node for the states, its `Ridge` node for the
readouts), on numpy's own i.i.d. U[-1, 1] input, with the protocol of
`esfq::capacity` (washout 200, train 2000, test 1000, k = 1..40, ridge 1e-6, MC_k the
squared correlation on the test steps). The input draws differ from esfq's, so the two
agree to sampling error, not bit for bit.

    pip install reservoirpy==0.4.2
    esfq reservoir --config C --memory-capacity --save-weights /tmp/w.json > mc.csv
    python3 benches/memory_capacity_reservoirpy.py /tmp/w.json [--esfq mc.csv] [--seed S]
"""

import argparse
import csv
import json

import numpy as np
from reservoirpy.nodes import Reservoir, Ridge

ACTIVATIONS = {"logistic": "sigmoid", "tanh": "tanh", "relu": "relu", "identity": "identity"}


def memory_capacity(weights, seed, washout=200, train=2000, test=1000, k_max=40, ridge=1e-6):
    w_in = np.array(weights["w_in"])
    w = np.array(weights["w"])
    n, m = w_in.shape
    res = Reservoir(
        units=n,
        lr=weights["leaking_rate"],
        W=w,
        Win=w_in,
        bias=0.0,
        activation=ACTIVATIONS[weights["activation"]],
        input_dim=m,
    )
    rng = np.random.default_rng(seed)
    u = rng.uniform(-1.0, 1.0, size=(washout + train + test, m))
    x = res.run(u)
    # Column j*K + (k-1) holds u_j(t - k).
    def targets(start, length):
        t = np.arange(start, start + length)
        return np.column_stack([u[t - k, j] for j in range(m) for k in range(1, k_max + 1)])

    tr, te = slice(washout, washout + train), slice(washout + train, washout + train + test)
    readout = Ridge(ridge=ridge)
    readout.fit(x[tr], targets(washout, train))
    pred = readout.run(x[te])
    truth = targets(washout + train, test)
    mc = np.array([np.corrcoef(pred[:, c], truth[:, c])[0, 1] ** 2 for c in range(m * k_max)])
    return mc.reshape(m, k_max)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("weights")
    p.add_argument("--esfq", help="the CSV that `esfq reservoir --memory-capacity` printed")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    weights = json.load(open(a.weights))
    mc = memory_capacity(weights, a.seed)
    print(f"ReservoirPy: total MC {mc.sum():.3f}, per input {[round(float(v), 3) for v in mc.sum(axis=1)]}")
    if a.esfq:
        ours = np.zeros_like(mc)
        for row in csv.DictReader(open(a.esfq)):
            ours[int(row["input"]), int(row["k"]) - 1] = float(row["mc"])
        print(f"esfq:        total MC {ours.sum():.3f}, per input {[round(float(v), 3) for v in ours.sum(axis=1)]}")
        print(f"largest |MC_k difference| {np.abs(mc - ours).max():.3f} (at input, k = "
              f"{np.unravel_index(np.abs(mc - ours).argmax(), mc.shape)[0]}, "
              f"{np.unravel_index(np.abs(mc - ours).argmax(), mc.shape)[1] + 1})")


if __name__ == "__main__":
    main()
