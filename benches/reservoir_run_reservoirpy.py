"""ReservoirPy's side of `cargo xtask bench`'s reservoir-trajectory row (issue 20).

Times `Reservoir.run` of ReservoirPy 0.4 over one 200-step trajectory of 4 inputs, the
work `esfq::esn::Reservoir::run` does for one training episode: N units, leaking rate
0.5, logistic activation, half of W and of W_in zero (ReservoirPy's own initialisers,
`normal` for W scaled to spectral radius 0.4, stored as scipy CSR as ReservoirPy does by
default, or dense with `--dense`). Initialisation (and its spectral radius) is outside the
timing. BLAS and OpenMP are pinned to one thread, as every esfq cell runs on one.

    pip install reservoirpy==0.4.2
    python3 benches/reservoir_run_reservoirpy.py [--sizes 20 200 1000 2000 5000] [--dense]

Prints one line per size: `reservoirpy N=<n> <storage> median_ms=<t> min_ms=<t>`.
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import reservoirpy  # noqa: E402
from reservoirpy.nodes import Reservoir  # noqa: E402


def inputs(steps):
    # The bench's deterministic input sequence (benches/core.rs).
    i = np.arange(steps * 4)
    return (((i % 37) / 37.0 - 0.5) * 0.4).reshape(steps, 4)


def time_run(n, steps, dense, repeats):
    res = Reservoir(
        units=n,
        lr=0.5,
        sr=0.4,
        input_scaling=1.0,
        input_connectivity=0.5,
        rc_connectivity=0.5,
        activation="sigmoid",
        input_dim=4,
        seed=0,
    )
    u = inputs(steps)
    res.run(u[:1])  # initialises W, W_in (and the spectral radius) outside the timing
    if dense and hasattr(res.W, "toarray"):
        res.W = res.W.toarray()
    times = []
    for _ in range(repeats):
        res.reset()
        start = time.perf_counter()
        res.run(u)
        times.append(time.perf_counter() - start)
    return 1e3 * float(np.median(times)), 1e3 * min(times), type(res.W).__name__


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[20, 200, 1000, 2000, 5000])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--dense", action="store_true", help="store W dense instead of CSR")
    parser.add_argument("--repeats", type=int, default=0, help="timed runs (0: by size)")
    args = parser.parse_args()
    print(f"# reservoirpy {reservoirpy.__version__}, numpy {np.__version__}, one thread")
    for n in args.sizes:
        repeats = args.repeats or (20 if n <= 1000 else 5)
        median, best, storage = time_run(n, args.steps, args.dense, repeats)
        print(f"reservoirpy N={n} {storage} median_ms={median:.3f} min_ms={best:.3f}", flush=True)


if __name__ == "__main__":
    main()
