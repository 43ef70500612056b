#!/usr/bin/env python3
"""kill -9 and --resume through the CLI (issue: checkpoint and restart).

Runs a small forced-pitch case three ways: uninterrupted; killed with
SIGKILL once a checkpoint exists and then resumed; and checks that the
resumed run's derivatives equal the uninterrupted run's to 1e-10, that its
history has one row per step with no gap or duplicate, and that
`dynderiv identify` reads the written history back to the same numbers.

    restart_cli_test.py DYNDERIV SCRATCH_DIR
"""
import csv
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

CLI = sys.argv[1]
SCRATCH = pathlib.Path(sys.argv[2]) / "dynderiv_restart_cli"

CASE = {
    "name": "restart through the CLI",
    "geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.03,
                             "chord": 1}},
    "grid": {"axial": 48, "normal": 20, "wall_spacing": 0.01,
             "growth_limit": 1.3, "outer_distance": 4},
    "flow": {"mach": 2},
    "reference": {"moment_center": {"x": 0.35}},
    "motion": {"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.2}},
    "numerics": {"steps_per_cycle": 32, "cfl": 10, "max_inner_iterations": 25,
                 "steady_residual_drop": 3, "checkpoint_interval": 8},
    # A tolerance no run meets: every run goes the full max_cycles.
    "identification": {"min_cycles": 2, "max_cycles": 5,
                       "convergence_tolerance": 1e-9},
}


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def run(out, *extra, check=True):
    r = subprocess.run([CLI, "run", str(SCRATCH / "case.json"), "--out",
                        str(out), "--quiet", "--threads", "1", *extra],
                       capture_output=True, text=True)
    if check and r.returncode != 0:
        fail(f"dynderiv run {extra} exited {r.returncode}: {r.stderr}")
    return r


def derivatives(doc):
    return {(d["name"], d["method"]): d["value"] for d in doc["derivatives"]}


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    SCRATCH.mkdir(parents=True)
    (SCRATCH / "case.json").write_text(json.dumps(CASE))

    whole = json.loads(run(SCRATCH / "whole").stdout)
    expected = derivatives(whole)
    if not expected or whole["steps"] != 5 * 32:
        fail(f"uninterrupted run: {whole['steps']} steps, {expected}")

    # Start, wait for the second checkpoint, kill -9 mid-way.
    killed = SCRATCH / "killed"
    proc = subprocess.Popen([CLI, "run", str(SCRATCH / "case.json"), "--out",
                             str(killed), "--quiet", "--threads", "1"],
                            stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    checkpoint = killed / "checkpoint.bin"
    deadline = time.time() + 120
    first = None
    while time.time() < deadline and proc.poll() is None:
        if checkpoint.exists():
            stamp = checkpoint.stat().st_mtime_ns
            if first is None:
                first = stamp
            elif stamp != first:
                break
        time.sleep(0.005)
    if proc.poll() is not None:
        fail("the run finished before it could be killed; make the case longer")
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    if proc.returncode != -signal.SIGKILL:
        fail(f"expected SIGKILL, got {proc.returncode}")
    if (killed / "result.json").exists():
        fail("a killed run left a result")

    resumed_run = run(killed, "--resume")
    resumed = json.loads(resumed_run.stdout)
    got = derivatives(resumed)
    if got.keys() != expected.keys():
        fail(f"derivative sets differ: {sorted(got)} vs {sorted(expected)}")
    worst = max(abs(got[k] - expected[k]) for k in expected)
    print(f"resumed vs uninterrupted: max |difference| = {worst:.3e} over "
          f"{len(expected)} derivatives")
    if worst > 1e-10:
        fail(f"resumed derivatives differ by {worst}")
    if not any("resumed from the checkpoint" in w for w in resumed["warnings"]):
        fail("the resumed run does not say it resumed")

    # The history: one row per step 0..N, strictly increasing time.
    rows = list(csv.DictReader(
        line for line in open(killed / "history.csv") if not line.startswith("#")))
    t = [float(r["t"]) for r in rows]
    if len(rows) != resumed["steps"] + 1 or any(b <= a for a, b in zip(t, t[1:])):
        fail(f"history has {len(rows)} rows for {resumed['steps']} steps or "
             "is not strictly increasing")

    # Read back by `dynderiv identify`.
    ident = subprocess.run([CLI, "identify", "--history",
                            str(killed / "history.csv"), "--motion", "pitch",
                            "--k", "0.2", "--amplitude-deg", "1",
                            "--mean-deg", "0", "--json"],
                           capture_output=True, text=True)
    if ident.returncode != 0:
        fail(f"identify: {ident.stderr}")
    again = derivatives(json.loads(ident.stdout))
    for key, value in got.items():
        if abs(again[key] - value) > 1e-9 * max(1.0, abs(value)):
            fail(f"identify of the history gives {key} = {again[key]}, "
                 f"the run {value}")
    print("history.csv identified again: the same derivatives")

    # VTK snapshots on request: one file per 40 steps on the moving grid,
    # indexed by flow.pvd with t* as the time.
    snaps = SCRATCH / "snapshots"
    run(snaps, "--vtk-every", "40")
    files = sorted(p.name for p in snaps.glob("flow_*.vts"))
    want = [f"flow_{n:06d}.vts" for n in range(0, 161, 40)]
    if files != want:
        fail(f"snapshots {files}, expected {want}")
    pvd = (snaps / "flow.pvd").read_text()
    if pvd.count("<DataSet") != len(want):
        fail(f"flow.pvd lists {pvd.count('<DataSet')} files")
    print("snapshots:", ", ".join(files))

    # A resume without a checkpoint is a clear error, not a fresh start.
    missing = run(SCRATCH / "empty", "--resume", check=False)
    if missing.returncode != 2 or "no checkpoint" not in missing.stderr:
        fail(f"resume without checkpoint: {missing.returncode} {missing.stderr}")
    print("ok")


if __name__ == "__main__":
    main()
