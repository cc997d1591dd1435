#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Python call overhead of the aerolpv package against the C++ numbers.

Measures, at the paper's trim point (alpha 2.29 deg, 203 m/s, 7000 m):

* one right-hand side ``Aircraft.derivatives(x, u)`` (numpy in, numpy out) and
  ``Aircraft.jacobians(x, u)``, against the C++ ``BM_ModelRhsValue`` (180 ns)
  and ``BM_ModelRhsValueAndJacobian`` (404 ns) of docs/performance.md;
* a 60 s simulation of deflection 1 (elevator -0.5 deg at 2 s), DOPRI5 at
  rtol 1e-8, atol 1e-10, 10 Hz output, through ``simulate_model`` (the C++
  integrator, one Python call) and through ``simulate`` (which also trims and
  parses the input spec), against the C++ ``BM_ModelSimulate60s/rtol_exp:8``
  (0.21 ms); median and minimum of individual calls, and the time the C++
  ``simulate()`` itself reports;
* the same 60 s run integrated by scipy's ``solve_ivp`` (RK45 and DOP853, rtol
  1e-8) calling the Python right-hand side, for scale.

Run:  PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--repeat 7] [--json]
Times are the best of `repeat` runs of many calls (CPU noise on a shared
machine only makes them larger).
"""
import argparse
import json
import math
import time

import numpy as np

import aerolpv

CPP_NS = {"rhs": 180.0, "rhs_jacobian": 404.0, "simulate_60s": 0.21e6}


def best_per_call(fn, calls, repeat):
    """Best time per call over `repeat` batches of `calls` calls, in seconds."""
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - t0) / calls)
    return best


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeat", type=int, default=7, help="batches per measurement (best is kept)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    args = p.parse_args()

    ac = aerolpv.load_b747()
    trim = aerolpv.trim_level_flight(ac, 2.29, 203.0, 7000.0)
    x, u = trim.x, trim.u
    xl, ul = list(x), list(u)
    results = {}

    results["rhs"] = best_per_call(lambda: ac.derivatives(x, u), 20000, args.repeat)
    results["rhs_lists"] = best_per_call(lambda: ac.derivatives(xl, ul), 20000, args.repeat)
    results["rhs_jacobian"] = best_per_call(lambda: ac.jacobians(x, u), 20000, args.repeat)
    results["noop_python_call"] = best_per_call(lambda: None, 20000, args.repeat)

    model = aerolpv.nonlinear_model(ac)
    signals = aerolpv.parse_input_specs(["elevator=step:2:-0.5"])
    opts = dict(duration_s=60.0, rate_hz=10.0, rtol=1e-8, atol=1e-10)
    run = aerolpv.simulate_model(model, x, u, signals, **opts)

    def timed_calls(fn, n):
        """(median, min) seconds over n individual calls, and the results' C++ wall times."""
        times, inside = [], []
        for _ in range(n):
            t0 = time.perf_counter()
            r = fn()
            times.append(time.perf_counter() - t0)
            inside.append(r.summary.wall_time_s)
        return float(np.median(times)), min(times), float(np.median(inside))

    med, low, inside = timed_calls(lambda: aerolpv.simulate_model(model, x, u, signals, **opts), 200)
    results["simulate_model_60s"] = med
    results["simulate_model_60s_min"] = low
    results["simulate_60s_cpp_wall"] = inside
    med, low, _ = timed_calls(
        lambda: aerolpv.simulate("nonlinear", 2.29, 203.0, 7000.0, inputs=["elevator=step:2:-0.5"], aircraft=ac,
                                 **opts), 200)
    results["simulate_60s_with_trim"] = med

    from scipy.integrate import solve_ivp

    du = np.array([math.radians(-0.5), 0.0, 0.0])

    def scipy_run(method):
        sol1 = solve_ivp(lambda t, y: ac.derivatives(y, u), (0.0, 2.0), x, method=method, rtol=1e-8, atol=1e-10)
        return solve_ivp(lambda t, y: ac.derivatives(y, u + du), (2.0, 60.0), sol1.y[:, -1], method=method,
                         rtol=1e-8, atol=1e-10, t_eval=np.linspace(2.0, 60.0, 581))

    nfev = {}
    for method in ("RK45", "DOP853"):
        nfev[method] = scipy_run(method).nfev
        results[f"scipy_{method}_60s"] = best_per_call(lambda: scipy_run(method), 3, max(2, args.repeat // 2))

    if args.json:
        print(json.dumps({"seconds": results, "cpp_ns": CPP_NS, "rhs_evaluations": run.summary.rhs_evaluations,
                          "scipy_nfev": nfev}))
        return
    ns = {k: v * 1e9 for k, v in results.items()}
    print("| measurement | Python | C++ (docs/performance.md) | ratio |")
    print("|---|---|---|---|")
    print(f"| one rhs, `Aircraft.derivatives(x, u)` (numpy arrays) | {ns['rhs']:.0f} ns | 180 ns | "
          f"{ns['rhs'] / CPP_NS['rhs']:.1f}x |")
    print(f"| one rhs, lists in | {ns['rhs_lists']:.0f} ns | 180 ns | {ns['rhs_lists'] / CPP_NS['rhs']:.1f}x |")
    print(f"| rhs + 5x8 Jacobian, `Aircraft.jacobians(x, u)` | {ns['rhs_jacobian']:.0f} ns | 404 ns | "
          f"{ns['rhs_jacobian'] / CPP_NS['rhs_jacobian']:.1f}x |")
    print(f"| empty Python call (`lambda: None`), for reference | {ns['noop_python_call']:.0f} ns | - | - |")
    print(f"| 60 s simulation, `simulate_model` (DOPRI5 rtol 1e-8, {run.summary.rhs_evaluations} rhs), "
          f"median (min) of 200 calls | {results['simulate_model_60s'] * 1e3:.3f} "
          f"({results['simulate_model_60s_min'] * 1e3:.3f}) ms | 0.21 ms | "
          f"{ns['simulate_model_60s'] / CPP_NS['simulate_60s']:.2f}x |")
    print(f"| of which inside C++ `simulate()` (`summary.wall_time_s`, median) | "
          f"{results['simulate_60s_cpp_wall'] * 1e3:.3f} ms | 0.21 ms | - |")
    print(f"| 60 s simulation, `simulate` (trim + spec parsing + run) | "
          f"{results['simulate_60s_with_trim'] * 1e3:.3f} ms | - | - |")
    for method in ("RK45", "DOP853"):
        print(f"| 60 s with scipy `solve_ivp` {method}, rtol 1e-8, Python rhs ({nfev[method]} rhs) | "
              f"{results[f'scipy_{method}_60s'] * 1e3:.1f} ms | 0.21 ms | "
              f"{results[f'scipy_{method}_60s'] * 1e9 / CPP_NS['simulate_60s']:.0f}x |")


if __name__ == "__main__":
    main()
