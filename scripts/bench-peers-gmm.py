#!/usr/bin/env python3
"""Times scikit-learn's GaussianMixture on tempo's model-selection benchmark: K = 1..4 full
covariance fits chosen by BIC on 60 three-dimensional pair timings (the size of one KIT
Bimanual Actions task), for data of the same kind as benchmarks/gmm.cpp (a two-mode and a
one-mode timing model). Prints milliseconds per selection, and tempo's when the path of
the bench_gmm binary is given:

    scripts/bench-peers-gmm.py [build/bench/benchmarks/bench_gmm]

Needs numpy and scikit-learn (Debian: python3-sklearn); says so and exits when they are
missing. Nothing here is part of the build or the tests.
"""

import json
import os
import subprocess
import sys
import time

# Multithreaded BLAS on 3x3 problems only adds overhead (tenfold here on two cores), and
# tempo runs on one thread: give scikit-learn one too, unless the caller chose otherwise.
for variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(variable, "1")

try:
    import numpy as np
    from sklearn.mixture import GaussianMixture
except ImportError as missing:
    print(f"bench-peers-gmm: scikit-learn is not importable ({missing}); on Debian install "
          "python3-sklearn and run this with /usr/bin/python3", file=sys.stderr)
    sys.exit(0)

SAMPLES = 60
DATASETS = 16
REPEATS = 5

# The models of benchmarks/gmm.cpp: (lambda_a, lambda_b, omega) in seconds.
TWO_MODES = (
    [0.65, 0.35],
    [np.array([1.1, 0.8, 1.6]), np.array([0.9, 1.0, -0.3])],
    [np.array([[0.04, 0.01, 0.02], [0.01, 0.03, 0.00], [0.02, 0.00, 0.09]]),
     np.array([[0.02, 0.00, 0.01], [0.00, 0.05, 0.02], [0.01, 0.02, 0.16]])],
)
ONE_MODE = ([1.0], TWO_MODES[1][:1], TWO_MODES[2][:1])


def draw(model, count, rng):
    weights, means, covariances = model
    picks = rng.choice(len(weights), size=count, p=weights)
    return np.array([rng.multivariate_normal(means[k], covariances[k]) for k in picks])


def select(samples, restarts):
    best = None
    for k in range(1, 5):
        fit = GaussianMixture(n_components=k, covariance_type="full", reg_covar=1e-6,
                              n_init=restarts, random_state=0).fit(samples)
        bic = fit.bic(samples)
        if best is None or bic < best:
            best = bic
    return best


def milliseconds_per_selection(model, restarts):
    rng = np.random.default_rng(100)
    datasets = [draw(model, SAMPLES, rng) for _ in range(DATASETS)]
    timings = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        for samples in datasets:
            select(samples, restarts)
        timings.append((time.perf_counter() - start) / DATASETS * 1e3)
    return min(timings)


def tempo_milliseconds(binary):
    run = subprocess.run([binary, "--benchmark_filter=^select_k1_to_k4(_unimodal)?/60$",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True)
    results = {}
    for entry in json.loads(run.stdout)["benchmarks"]:
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0}[entry["time_unit"]]
        results[entry["name"].split("/")[0]] = entry["real_time"] * scale
    return results


def main():
    tempo = tempo_milliseconds(sys.argv[1]) if len(sys.argv) > 1 else {}
    print(f"BIC selection over K = 1..4, {SAMPLES} samples in 3-D, ms per selection "
          f"(best of {REPEATS} passes over {DATASETS} datasets)")
    print(f"{'data':<10}{'sklearn n_init=1':>18}{'sklearn n_init=4':>18}{'tempo (4 restarts)':>20}")
    for label, model, name in (("two modes", TWO_MODES, "select_k1_to_k4"),
                               ("one mode", ONE_MODE, "select_k1_to_k4_unimodal")):
        single = milliseconds_per_selection(model, 1)
        four = milliseconds_per_selection(model, 4)
        ours = f"{tempo[name]:.3f}" if name in tempo else "(pass bench_gmm)"
        print(f"{label:<10}{single:>18.2f}{four:>18.2f}{ours:>20}")


if __name__ == "__main__":
    main()
