#!/usr/bin/env python3
"""The dealiased harmonic balance on the ANSR 5-caliber demo grid (issue 18;
cases/demo.json, 1 deg pitch about 3 calibers, k = 0.1): every derivative of
N = 1 over the odd instant counts M = 3 .. 11 (numerics.harmonic_oversampling
M/3), and of N = 2 at the factors 1, 1.4, 2 and 3, against the Richardson
value of converged dual time that docs/harmonic_balance_study.json holds.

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
    }
    (ROOT / "docs" / "harmonic_balance_dealiasing.json").write_text(
        json.dumps(doc, indent=2) + "\n")
    print(json.dumps(doc, indent=2))


if __name__ == "__main__":
    main()
