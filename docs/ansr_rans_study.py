#!/usr/bin/env python3
"""Grid convergence of the ANSR 5-caliber RANS pitch case (issue 15):
Cm_alpha, Cm_q + Cm_alphadot, CN_alpha and CN_q + CN_alphadot on three
grid levels with converged inner iterations, the observed order, the
Richardson value and the fine-grid convergence index, beside the Euler
values of docs/convergence_study.md and the engineering estimates.
Writes docs/ansr_rans_study.json; docs/viscous_flow.md quotes the figures.

    python3 docs/ansr_rans_study.py build/ci/client/dynderiv [threads] [levels] [reuse]

With `reuse`, levels whose output is already under build/ansr_rans/ are
read back rather than run again (their wall time from the last
docs/ansr_rans_study.json, or the level's files' times).

The case is cases/ansr/ansr_5cal_cg3_rans_pitch.json (Mach 2.5,
Re_d = 1.17e6, SA, pitch 1 deg about 3 calibers at k = 0.1) at 32 steps per
cycle (on the Euler medium grid 32 steps were 0.6 % from the time-step
limit for Cm_q + Cm_alphadot, docs/convergence_study.md); the grid
study takes each level's last cycle (last_cycle below). Each level
multiplies the cells by 1.5 in every direction and divides the wall spacing
by 1.5 (first-cell y+ about 1.5, 1 and 0.67); the growth ratio follows from
the count and the spacing (1.39, 1.25, 1.16), so the family is geometric.
"""
import json
import pathlib
import sys
import time

from grid_convergence import celik, last_cycle, run_level

ROOT = pathlib.Path(__file__).resolve().parent.parent
CLI = sys.argv[1]
THREADS = sys.argv[2] if len(sys.argv) > 2 else "0"
LEVELS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
REUSE = len(sys.argv) > 4 and sys.argv[4] == "reuse"
WORK = ROOT / "build" / "ansr_rans"
RATIO = 1.5
NAMES = ("Cm_alpha", "Cm_q_plus_alphadot", "CN_alpha", "CN_q_plus_alphadot")
# Euler, NND, finest grid of docs/convergence_study.json (80 x 32 x 64) and
# its Richardson values, same case and frequency.
EULER = {"Cm_alpha": {"fine": 2.60131, "richardson": 2.6367},
         "Cm_q_plus_alphadot": {"fine": -10.9100, "richardson": None},
         "CN_alpha": {"fine": 3.13424, "richardson": 3.1045}}


def previous_wall(level, out):
    """A reused level's wall time: the last study's, or from its case
    file's time (written just before the run) to its result's."""
    previous = ROOT / "docs" / "ansr_rans_study.json"
    if previous.exists():
        for lv in json.loads(previous.read_text())["levels"]:
            if lv["level"] == level:
                return lv["wall_s"]
    return ((out / "result.json").stat().st_mtime -
            (WORK / f"level{level}.json").stat().st_mtime)


def run(level):
    scale = RATIO ** level
    case = json.loads(
        (ROOT / "cases" / "ansr" / "ansr_5cal_cg3_rans_pitch.json")
        .read_text())
    case["name"] = f"ANSR 5 cal RANS pitch, grid level {level}"
    case["grid"] = {"axial": round(20 * scale),
                    "circumferential": round(8 * scale),
                    "normal": round(32 * scale), "half_body": True,
                    "wall_spacing": 3e-5 / scale, "growth_limit": 1.5}
    case["numerics"] = {"steps_per_cycle": 32}
    case["identification"] = {"min_cycles": 2, "max_cycles": 5,
                              "convergence_tolerance": 0.002}
    out = WORK / f"level{level}"
    if REUSE and (out / "result.json").exists():
        r = json.loads((out / "result.json").read_text())
        wall = previous_wall(level, out)
    else:
        r, out, wall = run_level(CLI, THREADS, WORK, level, case)
    # The integral method's values (the CLI's table shows the same).
    chosen = {d["name"]: d for d in r["derivatives"]
              if d["method"] == "integral" and d["name"] in NAMES}
    estimates = {e["theory"]: {d["name"]: d["value"]
                               for d in e["derivatives"] if d["name"] in NAMES}
                 for e in r["estimates"]}
    return {"level": level, "cells": r["cells"], "grid": case["grid"],
            "steps": r["steps"], "unconverged_solves": r["unconverged_solves"],
            "quality": r["quality"], "wall_s": round(wall, 1),
            "y_plus": r["y_plus"],
            "derivatives": {n: chosen[n]["value"] for n in NAMES},
            "last_cycle": last_cycle(
                out / "history.csv", case["numerics"]["steps_per_cycle"],
                case["motion"]["pitch"]["amplitude_deg"],
                case["motion"]["pitch"]["reduced_frequency"]),
            "std_errors": {n: chosen[n]["std_error"] for n in NAMES},
            "estimates": estimates}


def main():
    levels = [run(n) for n in range(LEVELS)]
    result = {"date": time.strftime("%Y-%m-%d"),
              "machine": "the project machine (AMD EPYC, 2 cores, shared)",
              "threads": THREADS, "ratio": RATIO, "euler": EULER,
              "levels": levels}
    if LEVELS >= 3:
        for name in NAMES:
            f, m, c = (lv["last_cycle"][name] for lv in levels[-1:-4:-1])
            result[f"{name}_celik"] = celik(f, m, c, RATIO)
    (ROOT / "docs" / "ansr_rans_study.json").write_text(
        json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
