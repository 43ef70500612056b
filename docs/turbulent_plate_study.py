#!/usr/bin/env python3
"""Grid convergence of the turbulent flat plate (the NASA Turbulence
Modeling Resource's 2-D zero-pressure-gradient case, SA) against the
Resource's CFL3D and FUN3D values. Writes docs/turbulent_plate_study.json;
docs/viscous_flow.md quotes the figures.

    python3 docs/turbulent_plate_study.py build/ci/client/dynderiv [threads] [levels]

The case is cases/flat_plate/turbulent_m0.2_re5e6.json: Mach 0.2, Re 5e6
per unit length, T∞ 300 K, the plate from x = 0 to 2 behind 0.33 of
symmetry plane, the top at 1 (the Resource's domain; the geometry's
upstream length, height and leading-edge spacing are in plate lengths). Each level doubles the cells in both
directions and halves the wall spacing and the leading-edge spacing (the
stretching ratios follow from the counts and the extent, so the family is
near-geometric, as the Resource's is). Each run is converged 8 orders.
The observed order, the extrapolated value and the fine-grid convergence
index are Celik et al.'s (J. Fluids Eng. 130, 078001, 2008), as the
Resource reports its own.
"""
import csv
import json
import pathlib
import sys
import time

from grid_convergence import celik, run_level

ROOT = pathlib.Path(__file__).resolve().parent.parent
CLI = sys.argv[1]
THREADS = sys.argv[2] if len(sys.argv) > 2 else "0"
LEVELS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
WORK = ROOT / "build" / "turbulent_plate"
STATION = 0.970084071  # the Resource's x for Cf

# The Resource's values on its finest grid, 545 x 385 (208 896 cells):
# FlatPlate/SA/cf_convergence.dat and drag_convergence.dat (the drag on
# the reference area 2, the plate's).
REFERENCE = {"CFL3D": {"cf": 0.270562153e-2, "cd": 0.285985288e-2},
             "FUN3D": {"cf": 0.270540473e-2, "cd": 0.2852469e-2}}


def station_cf(wall_csv):
    rows = list(csv.DictReader(open(wall_csv)))
    xs = [float(r["x"]) for r in rows]
    cf = [float(r["cf_x"]) for r in rows]
    for a in range(len(xs) - 1):
        if xs[a] <= STATION <= xs[a + 1]:
            t = (STATION - xs[a]) / (xs[a + 1] - xs[a])
            return cf[a] + t * (cf[a + 1] - cf[a])
    raise RuntimeError(f"{wall_csv}: no wall face brackets x = {STATION}")


def run(level):
    scale = 2 ** level
    case = json.loads(
        (ROOT / "cases" / "flat_plate" / "turbulent_m0.2_re5e6.json")
        .read_text())
    case["name"] = f"TMR 2DZP SA, level {level}"
    case["grid"] = {"axial": 64 * scale, "normal": 48 * scale,
                    "wall_spacing": 1.06e-5 / scale, "growth_limit": 1.3}
    # In plate lengths: 0.004 at the coarsest.
    case["geometry"]["flat_plate"]["leading_edge_spacing"] = 0.002 / scale
    case["numerics"].update({"steady_residual_drop": 8,
                             "steady_max_iterations": 1000})
    r, out, wall = run_level(CLI, THREADS, WORK, level, case)
    return {"level": level, "cells": r["cells"],
            "iterations": r["iterations"],
            "orders": round(r["residual_drop"], 2),
            "converged": r["converged"],
            "wall_s": round(wall, 1),
            "y_plus": r["y_plus"],
            "cf_097": station_cf(out / "wall.csv"),
            # CA is on Lref² = 1; the Resource's drag is on the plate, 2.
            "cd": r["coefficients"]["CA"] / 2.0}


def main():
    levels = [run(n) for n in range(LEVELS)]
    result = {"date": time.strftime("%Y-%m-%d"),
              "machine": "the project machine, 2 cores, shared",
              "threads": THREADS, "reference": REFERENCE, "levels": levels}
    for name in ("cf_097", "cd"):
        if LEVELS >= 3:
            f, m, c = (levels[-1][name], levels[-2][name], levels[-3][name])
            result[f"{name}_celik"] = celik(f, m, c)
        key = "cf" if name == "cf_097" else "cd"
        result[f"{name}_fine_vs_cfl3d_pct"] = 100 * (
            levels[-1][name] / REFERENCE["CFL3D"][key] - 1)
    (ROOT / "docs" / "turbulent_plate_study.json").write_text(
        json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
