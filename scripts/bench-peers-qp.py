#!/usr/bin/env python3
"""Times cvxopt's dense QP solver (cvxopt.solvers.qp, an interior-point method) on random
strictly convex problems built like benchmarks/qp.cpp's: n variables, 2n inequalities,
G = M M'/n + I, Gaussian rows, n/2 of them active at a planted optimum x* with multipliers in
[0.1, 1], the others with slack between 0.1 and 1 times their row norm. The problems are drawn
with numpy from the same distribution, not bit for bit the same ones.

With --tempo BINARY (by default build/bench/benchmarks/bench_qp when it exists, as built by
scripts/bench qp) tempo's fresh_solver benchmark is run too and shown beside cvxopt.

Needs cvxopt and numpy (Debian: python3-cvxopt); without them it says so and exits 0.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

try:
    import numpy
    import cvxopt
    import cvxopt.solvers
except ImportError as missing:
    print(f"bench-peers-qp: skipped, {missing.name} is not importable "
          "(Debian: apt-get install python3-cvxopt)")
    sys.exit(0)


def planted_problem(n, random):
    m = 2 * n
    root = random.standard_normal((n, n))
    hessian = root @ root.T / n + numpy.eye(n)
    rows = random.standard_normal((m, n))
    optimum = random.standard_normal(n)
    order = random.permutation(m)
    multipliers = numpy.zeros(m)
    rhs = rows @ optimum
    active = n // 2
    multipliers[order[:active]] = random.uniform(0.1, 1.0, active)
    inactive = order[active:]
    rhs[inactive] += random.uniform(0.1, 1.0, m - active) * numpy.linalg.norm(rows[inactive], axis=1)
    gradient = -hessian @ optimum - rows.T @ multipliers
    return hessian, gradient, rows, rhs, optimum


def time_cvxopt(n, problems, repeats):
    cvxopt.solvers.options["show_progress"] = False
    seconds = []
    iterations = []
    worst_error = 0.0
    for hessian, gradient, rows, rhs, optimum in problems:
        arguments = [cvxopt.matrix(hessian), cvxopt.matrix(gradient),
                     cvxopt.matrix(rows), cvxopt.matrix(rhs)]
        for _ in range(repeats):
            start = time.perf_counter()
            solution = cvxopt.solvers.qp(*arguments)
            seconds.append(time.perf_counter() - start)
        if solution["status"] != "optimal":
            raise SystemExit(f"cvxopt: status {solution['status']} for n = {n}")
        iterations.append(solution["iterations"])
        x = numpy.array(solution["x"]).ravel()
        worst_error = max(worst_error, numpy.abs(x - optimum).max() / (1 + numpy.abs(optimum).max()))
    return statistics.median(seconds), statistics.mean(iterations), worst_error


def tempo_times(binary):
    output = subprocess.run(
        [binary, "--benchmark_filter=fresh_solver", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    times = {}
    for entry in json.loads(output)["benchmarks"]:
        n = int(entry["name"].split("/")[1])
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[entry["time_unit"]]
        times[n] = entry["cpu_time"] * scale
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10, 50, 100, 200])
    parser.add_argument("--problems", type=int, default=8, help="random problems per size")
    parser.add_argument("--repeats", type=int, default=5, help="timed solves per problem")
    parser.add_argument("--seed", type=int, default=1)
    default_binary = os.path.join(os.path.dirname(__file__), "..", "build", "bench",
                                  "benchmarks", "bench_qp")
    parser.add_argument("--tempo", default=default_binary if os.path.exists(default_binary) else None,
                        help="tempo's bench_qp binary, to run beside cvxopt")
    arguments = parser.parse_args()

    tempo = tempo_times(arguments.tempo) if arguments.tempo else {}
    random = numpy.random.default_rng(arguments.seed)
    print(f"cvxopt {cvxopt.__version__}, numpy {numpy.__version__}; "
          f"{arguments.problems} problems x {arguments.repeats} solves per size, median time")
    print(f"{'n':>5} {'cvxopt':>12} {'iterations':>11} {'max |x - x*|':>13}"
          + (f" {'tempo':>12} {'speed-up':>9}" if tempo else ""))
    for n in arguments.sizes:
        problems = [planted_problem(n, random) for _ in range(arguments.problems)]
        seconds, iterations, error = time_cvxopt(n, problems, arguments.repeats)
        line = f"{n:>5} {seconds * 1e6:>9.1f} us {iterations:>11.1f} {error:>13.1e}"
        if n in tempo:
            line += f" {tempo[n] * 1e6:>9.1f} us {seconds / tempo[n]:>8.0f}x"
        print(line)


if __name__ == "__main__":
    main()
