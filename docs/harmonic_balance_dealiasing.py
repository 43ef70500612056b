#!/usr/bin/env python3
"""The dealiased harmonic balance (issue 18):

1. The ANSR 5-caliber demo grid (cases/demo.json, 1 deg pitch about 3
   calibers, k = 0.1): every derivative of N = 1 over the odd instant counts
   M = 3 .. 11 (numerics.harmonic_oversampling M/3), and of N = 2 at the
   factors 1, 1.4, 2 and 3, against the Richardson value of converged dual
   time that docs/harmonic_balance_study.json holds.
2. A laminar section (0.5 % diamond, Mach 2, Re 1e5, its default grid,
   0.5 deg pitch about 0.3 c, k = 0.1): N = 1 and 2 at the factors 1 and 2
   against dual time at 32 and 64 steps a cycle (5-order inner iterations,
   the first cycle discarded) and their Richardson value.

Writes docs/harmonic_balance_dealiasing.json; docs/harmonic_balance.md
("Dealiasing") quotes it. CI's coarse version is HarmonicBalanceTest's
oversampled N = 1 beside each thin-section comparison.

    python3 docs/harmonic_balance_dealiasing.py build/ci/client/dynderiv [threads]
"""
import json
import pathlib
import platform
import sys
import time

from grid_convergence import run_level
from harmonic_balance_study import NAMES, compare, demo

ROOT = pathlib.Path(__file__).resolve().parent.parent
CLI = sys.argv[1]
THREADS = sys.argv[2] if len(sys.argv) > 2 else "2"
WORK = ROOT / "build" / "harmonic_balance_dealiasing"


def solve(tag, harmonics, factor):
    case = demo(1.0, 0.0)
    case["numerics"] = {"time_method": "harmonic_balance",
                        "harmonics": harmonics,
                        "harmonic_oversampling": factor}
    case["identification"] = {"methods": ["integral"]}
    result, _, wall = run_level(CLI, THREADS, WORK, tag, case)
    return result, round(wall, 1)


LAMINAR = {
    "name": "laminar diamond in pitch",
    "geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.005,
                             "chord": 1}},
    "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 1e5},
    "reference": {"moment_center": {"x": 0.3}},
    "motion": {"pitch": {"amplitude_deg": 0.5, "reduced_frequency": 0.1}}}


def laminar():
    dual = {}
    for steps in (32, 64):
        case = dict(LAMINAR)
        case["numerics"] = {"steps_per_cycle": steps,
                            "inner_residual_drop": 5,
                            "max_inner_iterations": 200}
        case["identification"] = {"methods": ["integral"],
                                  "transient_cycles": 1, "min_cycles": 1,
                                  "max_cycles": 2}
        result, _, wall = run_level(CLI, THREADS, WORK, f"lam_dt{steps}",
                                    case)
        dual[steps] = {"wall_s": round(wall, 1),
                       "unconverged_solves": result["unconverged_solves"],
                       "derivatives": {d["name"]: d["value"]
                                       for d in result["derivatives"]
                                       if d["method"] == "integral"}}
    richardson = {n: dual[64]["derivatives"][n] +
                  (dual[64]["derivatives"][n] - dual[32]["derivatives"][n]) / 3
                  for n in NAMES}
    balance = []
    for harmonics in (1, 2):
        for factor in (1, 2):
            case = dict(LAMINAR)
            case["numerics"] = {"time_method": "harmonic_balance",
                                "harmonics": harmonics,
                                "harmonic_oversampling": factor}
            case["identification"] = {"methods": ["integral"]}
            result, _, wall = run_level(CLI, THREADS, WORK,
                                        f"lam_n{harmonics}_f{factor}", case)
            final = {d["name"]: d["value"] for d in result["derivatives"]}
            balance.append({
                "harmonics": harmonics, "factor": factor,
                "wall_s": round(wall, 1),
                "iterations": [s["iterations"]
                               for s in result["harmonic_balance"]],
                "derivatives": final,
                "std_errors": {d["name"]: d["std_error"]
                               for d in result["derivatives"]},
                "vs_richardson_pct": compare(final, richardson)})
    return {"dual_time": dual, "richardson": richardson,
            "harmonic_balance": balance}


def main():
    WORK.mkdir(parents=True, exist_ok=True)
    study = json.loads((ROOT / "docs" / "harmonic_balance_study.json")
                       .read_text())
    reference = study["small_amplitude"]["richardson"]
    one = []
    for instants in (3, 5, 7, 9, 11):
        result, wall = solve(f"n1_m{instants}", 1, instants / 3)
        solve1 = result["harmonic_balance"][-1]
        values = {d["name"]: d["value"] for d in solve1["derivatives"]}
        one.append({"instants": instants, "wall_s": wall,
                    "iterations": solve1["iterations"],
                    "derivatives": values,
                    "vs_richardson_pct": compare(values, reference)})
    two = []
    for factor in (1, 1.4, 2, 3):
        result, wall = solve(f"n2_f{factor}", 2, factor)
        final = {d["name"]: d["value"] for d in result["derivatives"]}
        errors = {d["name"]: d["std_error"] for d in result["derivatives"]}
        two.append({"factor": factor, "wall_s": wall,
                    "solves": [{"harmonics": s["harmonics"],
                                "iterations": s["iterations"]}
                               for s in result["harmonic_balance"]],
                    "derivatives": final, "std_errors": errors,
                    "vs_richardson_pct": compare(final, reference)})
    doc = {
        "date": time.strftime("%Y-%m-%d"),
        "machine": f"{platform.node()}, {platform.processor() or 'cpu'}, "
                   f"threads {THREADS}",
        "reference": {n: reference[n] for n in NAMES},
        "one_harmonic_by_instants": one,
        "two_harmonics_by_factor": two,
        "laminar_section": laminar(),
    }
    (ROOT / "docs" / "harmonic_balance_dealiasing.json").write_text(
        json.dumps(doc, indent=2) + "\n")
    print(json.dumps(doc, indent=2))


if __name__ == "__main__":
    main()
