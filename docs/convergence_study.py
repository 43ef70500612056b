#!/usr/bin/env python3
"""Grid and time-step convergence of one ANSR case, with Richardson
extrapolation (DESIGN.md rung 8). Writes docs/convergence_study.json;
docs/convergence_study.md quotes the figures.

    python3 docs/convergence_study.py build/release/client/dynderiv [threads]

The case is cases/demo.json (ANSR 5 calibers, M 2.5, pitch about 3
calibers, k = 0.1). Grids: three levels refined by 2 in every direction
with the wall spacing halved, at 32 steps per cycle; time steps: 16, 32, 64
per cycle on the middle grid. Inner iterations are converged three orders
so that they do not mask the discretization error.
"""
import json
import math
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
CLI = sys.argv[1]
THREADS = sys.argv[2] if len(sys.argv) > 2 else "0"
WORK = ROOT / "build" / "convergence"
NAMES = ("Cm_alpha", "Cm_q_plus_alphadot", "CN_alpha")


def run(label, grid, steps):
    case = json.loads((ROOT / "cases" / "demo.json").read_text())
    case["name"] = f"ANSR 5 cal convergence: {label}"
    case["grid"].update(grid)
    case["numerics"].update({"steps_per_cycle": steps,
                             "max_inner_iterations": 80,
                             "inner_residual_drop": 3})
    case["identification"].update({"convergence_tolerance": 0.002,
                                   "max_cycles": 6})
    WORK.mkdir(parents=True, exist_ok=True)
    path = WORK / f"{label}.json"
    path.write_text(json.dumps(case))
    start = time.time()
    out = subprocess.run([CLI, "run", str(path), "--quiet", "--threads",
                          THREADS], check=True, capture_output=True,
                         text=True).stdout
    r = json.loads(out)
    values = {d["name"]: d["value"] for d in r["derivatives"]
              if d["method"] == "integral"}
    return {"label": label, "cells": r["cells"], "steps_per_cycle": steps,
            "cycles": r["cycles"], "wall_s": round(time.time() - start, 1),
            "values": {n: values[n] for n in NAMES}}


def richardson(coarse, medium, fine, ratio=2.0):
    """Observed order and extrapolated value from three levels."""
    d1, d2 = coarse - medium, medium - fine
    if d1 == 0 or d2 == 0 or d1 / d2 <= 0:
        return {"order": None, "extrapolated": None,
                "note": "not monotone: no Richardson estimate"}
    p = math.log(d1 / d2) / math.log(ratio)
    exact = fine + (fine - medium) / (ratio ** p - 1)
    return {"order": p, "extrapolated": exact,
            "fine_error_pct": 100 * (fine - exact) / exact}


def main():
    grids = [("grid-coarse", {"axial": 20, "circumferential": 8,
                              "normal": 16, "wall_spacing": 0.008,
                              "growth_limit": 1.4}),
             ("grid-medium", {"axial": 40, "circumferential": 16,
                              "normal": 32, "wall_spacing": 0.004,
                              "growth_limit": 1.4}),
             ("grid-fine", {"axial": 80, "circumferential": 32,
                            "normal": 64, "wall_spacing": 0.002,
                            "growth_limit": 1.4})]
    results = {"grid": [run(label, g, 32) for label, g in grids]}
    medium = grids[1][1]
    results["time"] = [run(f"time-{n}", medium, n) for n in (16, 32, 64)]
    for study, levels in (("grid", results["grid"]),
                          ("time", results["time"])):
        results[f"{study}_richardson"] = {
            n: richardson(*(lv["values"][n] for lv in levels)) for n in NAMES}
    (ROOT / "docs" / "convergence_study.json").write_text(
        json.dumps(results, indent=2) + "\n")
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
