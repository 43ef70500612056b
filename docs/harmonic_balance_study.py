#!/usr/bin/env python3
"""Harmonic balance against dual time on the ANSR 5-caliber demo grid
(issue 18; cases/demo.json, 20 480 cells, Mach 2.5, pitch about 3 calibers,
k = 0.1):

1. 1 deg pitch: dual time at 32 and 64 steps a cycle (5-order inner
   iterations, the first cycle discarded, the last cycle's first Fourier
   coefficients) and their Richardson value, beside harmonic balance with
   N = 1 and 2 (one run: N = 2 starts from N = 1), with the wall times.
2. The nonlinear case: 10 deg about a mean of 5 deg, dual time at 64 steps
   beside harmonic balance with N = 3, and the harmonic ratio of each.

Writes docs/harmonic_balance_study.json; docs/harmonic_balance.md quotes it.

    python3 docs/harmonic_balance_study.py build/ci/client/dynderiv [threads]
"""
import json
import pathlib
import platform
import sys
import time

from grid_convergence import last_cycle, run_level

ROOT = pathlib.Path(__file__).resolve().parent.parent
CLI = sys.argv[1]
THREADS = sys.argv[2] if len(sys.argv) > 2 else "2"
WORK = ROOT / "build" / "harmonic_balance"
NAMES = ("CN_alpha", "Cm_alpha", "Cm_q_plus_alphadot", "CN_q_plus_alphadot")


def demo(amplitude, mean):
    case = json.loads((ROOT / "cases" / "demo.json").read_text())
    case["motion"] = {"pitch": {"amplitude_deg": amplitude, "mean_deg": mean,
                                "reduced_frequency": 0.1}}
    return case


def dual_time(tag, case, steps, cycles=2):
    case = dict(case)
    case["numerics"] = {"steps_per_cycle": steps, "inner_residual_drop": 5,
                        "max_inner_iterations": 200}
    case["identification"] = {"methods": ["integral"], "transient_cycles": 1,
                              "min_cycles": 1, "max_cycles": cycles}
    result, out, wall = run_level(CLI, THREADS, WORK, tag, case)
    pitch = case["motion"]["pitch"]
    values = last_cycle(out / "history.csv", steps, pitch["amplitude_deg"],
                        pitch["reduced_frequency"])
    return {"steps_per_cycle": steps, "wall_s": round(wall, 1),
            "derivatives": values,
            "harmonic_ratio": result["identification"]["harmonic_ratio"],
            "unconverged_solves": result["unconverged_solves"]}


def harmonic_balance(tag, case, harmonics):
    case = dict(case)
    case["numerics"] = {"time_method": "harmonic_balance",
                        "harmonics": harmonics}
    case["identification"] = {"methods": ["integral"]}
    result, _, wall = run_level(CLI, THREADS, WORK, tag, case)
    final = {d["name"]: d["value"] for d in result["derivatives"]}
    errors = {d["name"]: d["std_error"] for d in result["derivatives"]}
    return {"harmonics": harmonics, "wall_s": round(wall, 1),
            "solves": result["harmonic_balance"],
            "derivatives": final, "std_errors": errors,
            "harmonic_ratio": result["identification"]["harmonic_ratio"],
            "converged": result["converged"]}


def compare(values, reference):
    return {n: round(100 * (values[n] / reference[n] - 1), 3) for n in NAMES}


def main():
    WORK.mkdir(parents=True, exist_ok=True)
    small = demo(1.0, 0.0)
    coarse = dual_time("dt32", small, 32)
    fine = dual_time("dt64", small, 64)
    richardson = {n: fine["derivatives"][n] +
                  (fine["derivatives"][n] - coarse["derivatives"][n]) / 3
                  for n in NAMES}
    hb = harmonic_balance("hb2", small, 2)
    # The N = 2 run's first solve is the N = 1 harmonic balance.
    hb1 = {d["name"]: d["value"] for d in hb["solves"][0]["derivatives"]}
    large = demo(10.0, 5.0)
    dt_large = dual_time("dt64_large", large, 64, cycles=3)
    hb_large = harmonic_balance("hb3_large", large, 3)
    doc = {
        "date": time.strftime("%Y-%m-%d"),
        "machine": f"{platform.node()}, {platform.processor() or 'cpu'}, "
                   f"threads {THREADS}",
        "small_amplitude": {
            "dual_time": [coarse, fine], "richardson": richardson,
            "harmonic_balance_2": hb,
            "hb1_vs_richardson_pct": compare(hb1, richardson),
            "hb2_vs_richardson_pct": compare(hb["derivatives"], richardson),
            "speedup_vs_dt64": round(fine["wall_s"] / hb["wall_s"], 1)},
        "nonlinear_10deg_about_5deg": {
            "dual_time": dt_large, "harmonic_balance_3": hb_large,
            "hb3_vs_dt64_pct": compare(hb_large["derivatives"],
                                       dt_large["derivatives"])},
    }
    (ROOT / "docs" / "harmonic_balance_study.json").write_text(
        json.dumps(doc, indent=2) + "\n")
    print(json.dumps(doc, indent=2))


if __name__ == "__main__":
    main()
