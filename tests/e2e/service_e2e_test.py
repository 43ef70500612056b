#!/usr/bin/env python3
"""End to end on loopback with a real tiny case (issue: the service).

submit -> watch (progress arrives; a watcher that disconnects resumes from
its cursor and misses nothing) -> results -> query finds it; the same spec
again returns the same case; the Python client and the `dynderiv` CLI
read the same numbers.

    service_e2e_test.py DYNDERIVD DYNDERIV SCRATCH
"""
import json
import shutil
import subprocess
import sys

from daemon_harness import (ROOT, Daemon, check, check_contiguous,
                            derivative_map, fail, tiny_case)

DAEMON, CLI, SCRATCH = sys.argv[1], sys.argv[2], sys.argv[3] + "/service_e2e"


def cli(address, *args, expect=0):
    r = subprocess.run([CLI, *args, "--server", address], capture_output=True,
                       text=True, timeout=120)
    if r.returncode != expect:
        fail(f"dynderiv {' '.join(args)} exited {r.returncode}, expected "
             f"{expect}:\n{r.stdout}\n{r.stderr}")
    return r


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    with Daemon(DAEMON, SCRATCH) as d:
        c = d.client()
        check(c.health() == "SERVING", "health is not SERVING")
        spec = tiny_case(name="e2e service case", tags=["e2e", "service"])
        case = c.submit(spec, request_id="e2e-request-1")
        check(not case.existing, "a first submission came back existing")
        cid = case.id
        check(case.state == "QUEUED", f"new case is {case.state}")

        # A watcher that drops after a few events, then resumes.
        first, cursor = [], 0
        for event in c.watch(cid):
            first.append(event)
            cursor = event.sequence
            if len(first) == 4:
                break
        resumed = list(c.watch(cid, after_sequence=cursor))
        full = list(c.watch(cid))
        seqs = [e.sequence for e in first + resumed]
        check(seqs == list(range(1, len(seqs) + 1)),
              f"resumed watch is not contiguous: {seqs}")
        check(seqs == [e.sequence for e in full],
              "resumed watch differs from a full replay")
        states = [e.state for e in full if e.kind == "state"]
        check(states == ["QUEUED", "RUNNING", "SUCCEEDED"],
              f"state events {states}")
        progress = [e.progress for e in full if e.kind == "progress"]
        check(len(progress) >= 3, f"only {len(progress)} progress events")
        check(any(p.cycle >= 1 for p in progress),
              "no progress event reports a completed cycle")
        check(any("Cm" in p.coefficients for p in progress),
              "progress events carry no coefficients")
        check(any(e.kind == "derivatives" for e in full),
              "no per-cycle derivative event")
        check(progress[-1].percent == 100.0,
              f"last progress is {progress[-1].percent} %")

        # Results, with provenance, in both normalizations.
        got = c.get(cid)
        check(got.state == "SUCCEEDED", f"case ended {got.state}")
        res = c.derivatives(cid)
        values = derivative_map(res)
        damping = values[("Cm_q_plus_alphadot", "integral")]
        check(-0.2 < damping < -0.05, f"Cm_q+alphadot = {damping}")
        check(("Cm_q_plus_alphadot", "linear_supersonic") in values,
              "the engineering estimates are not stored beside the CFD")
        prov = res[0].provenance
        check(prov.case_id == cid and prov.spec_hash == got.spec_hash
              and prov.grid_cells == 960
              and prov.cycles_used >= 1 and prov.solver_version,
              f"provenance incomplete: {prov}")
        half = derivative_map(c.derivatives(cid, normalization="L_OVER_2V"))
        check(abs(half[("Cm_q_plus_alphadot", "integral")] - 2 * damping)
              < 1e-12 and half[("Cm_alpha", "integral")]
              == values[("Cm_alpha", "integral")],
              "L/2V does not double rate derivatives only")

        # The time history: one sample per step, 4 cycles of 32 steps.
        h = c.history(cid, channels=["t", "alpha_deg", "Cm"])
        check_contiguous(h, "history")
        check(len(h) == 129, f"{len(h)} samples, expected 129")
        check(max(h["alpha_deg"]) > 0.99 and min(h["alpha_deg"]) < -0.99,
              "alpha history does not swing +-1 degree")
        strided = c.history(cid, channels=["Cm"], stride=32)
        check(strided.steps == (0, 32, 64, 96, 128),
              f"stride 32 gave steps {strided.steps}")

        # The database finds it, by condition and by geometry parameter.
        rows = c.query(geometry_family="SECTION", mach=(1.9, 2.1),
                       reduced_frequency=0.2, cg_x_fraction=(0.3, 0.4),
                       names=["Cm_q_plus_alphadot"], methods=["integral"],
                       geometry_parameters={"section.thickness_ratio": 0.03})
        check(len(rows) == 1 and rows[0].derivative.value == damping,
              f"query rows {rows}")
        check(not c.query(mach=(3, 4)), "a Mach 3..4 query found the case")
        check(not c.query(geometry_parameters={"section.thickness_ratio":
                                               (0.05, None)}),
              "a thickness > 5 % query found the case")

        # Same request id, then the same spec under another name: one case.
        again = c.submit(spec, request_id="e2e-request-1")
        check(again.existing and again.id == cid, "request id not idempotent")
        renamed = c.submit(tiny_case(name="another label", tags=["x"]))
        check(renamed.existing and renamed.id == cid,
              "an identical canonical spec made a second case")
        forced = c.submit(spec, force=True)
        check(not forced.existing and forced.id != cid,
              "force did not queue a new case")
        c.cancel(forced.id)
        # The grid is built once per case: at submission (never for a
        # repeat), and the worker runs on that grid.
        log = "".join(d.log)
        built = log.count(f"{cid}: queued")
        check(built == 1 and "cells built at submission" in log,
              f"{cid} admitted {built} times:\n{log[-2000:]}")
        check(f"{cid}: using the grid built at submission" in log,
              f"the worker built {cid}'s grid again:\n{log[-2000:]}")

        # The CLI over the same daemon.
        addr = d.address
        r = cli(addr, "results", cid, "--json")
        cli_values = {(x["name"], x["method"]): x["value"]
                      for x in json.loads(r.stdout)["derivatives"]}
        check(cli_values == values, "CLI results differ from the Python client")
        r = cli(addr, "history", cid, "--channels", "t,Cm", "--csv")
        lines = r.stdout.strip().splitlines()
        check(lines[0] == "step,t,Cm" and len(lines) == 130,
              f"CLI history CSV: {lines[:2]} ... {len(lines)} lines")
        r = cli(addr, "query", "--family", "SECTION", "--mach", "2",
                "--name", "Cm_q_plus_alphadot", "--method", "integral")
        check(cid in r.stdout and " EULER " in r.stdout,
              "CLI query does not list the case with its flow model")
        r = cli(addr, "query", "--family", "SECTION", "--model", "RANS_SA")
        check(cid not in r.stdout and "no derivatives match" in r.stdout,
              f"CLI query --model RANS_SA:\n{r.stdout}")
        r = cli(addr, "list", "--state", "SUCCEEDED", "--tag", "service")
        check(cid in r.stdout and "e2e service case" in r.stdout,
              "CLI list does not show the case")
        r = cli(addr, "show", cid)
        check("SUCCEEDED" in r.stdout and got.spec_hash in r.stdout,
              "CLI show")
        spec_file = d.scratch / "second.json"
        spec_file.write_text(json.dumps(tiny_case(
            name="e2e via CLI", motion={"plunge": {"amplitude_deg": 1,
                                                   "reduced_frequency": 0.2}})))
        r = cli(addr, "submit", str(spec_file), "--wait", "--tag", "cli")
        check("SUCCEEDED" in r.stderr and "Cm_alphadot" in r.stdout,
              f"CLI submit --wait:\n{r.stdout}\n{r.stderr}")
        # The CI gate script: the same physics comes from the database.
        gate = [sys.executable, str(ROOT / "client/python/examples/"
                                    "check_derivative.py"),
                str(d.scratch / "gate.json"), "--server", addr,
                "--derivative", "Cm_q_plus_alphadot", "--method", "integral"]
        (d.scratch / "gate.json").write_text(json.dumps(spec))
        r = subprocess.run(gate + ["--expected", repr(damping)],
                           capture_output=True, text=True, timeout=120)
        check(r.returncode == 0 and "from the database" in r.stdout,
              f"CI gate on the same value: {r.returncode} {r.stdout}")
        r = subprocess.run(gate + ["--expected", repr(1.1 * damping),
                                   "--tolerance", "0.05"],
                           capture_output=True, text=True, timeout=120)
        check(r.returncode == 1 and "MOVED" in r.stdout,
              f"CI gate on a moved value: {r.returncode} {r.stdout}")
        r = subprocess.run(gate + ["--baseline-case", cid],
                           capture_output=True, text=True, timeout=120)
        check(r.returncode == 0, f"CI gate against a baseline case: {r.stdout}")
        # The same case by harmonic balance: another case, its periodic
        # response stored as a history of one cycle, found by time method.
        balance = tiny_case(name="e2e harmonic balance")
        del balance["numerics"]["steps_per_cycle"]
        balance["numerics"]["time_method"] = "harmonic_balance"
        balance["numerics"]["harmonics"] = 1
        hb = c.submit(balance)
        check(not hb.existing and hb.id != cid,
              "a harmonic balance was deduplicated onto the dual-time case")
        states = [e.state for e in c.watch(hb.id) if e.kind == "state"]
        check(states[-1] == "SUCCEEDED", f"harmonic balance ended {states}")
        hb_values = derivative_map(c.derivatives(hb.id))
        hb_damping = hb_values[("Cm_q_plus_alphadot", "integral")]
        check(abs(hb_damping / damping - 1) < 0.05,
              f"harmonic balance damping {hb_damping} against dual time "
              f"{damping}")
        hh = c.history(hb.id, channels=["t", "Cm"])
        check(len(hh) == 65, f"harmonic-balance history has {len(hh)} samples")
        rows = c.query(names=["Cm_q_plus_alphadot"], methods=["integral"],
                       time_methods=["HARMONIC_BALANCE"])
        check([r.derivative.provenance.case_id for r in rows] == [hb.id]
              and rows[0].time_method == "HARMONIC_BALANCE",
              f"time-method query rows {rows}")
        r = cli(addr, "query", "--name", "Cm_q_plus_alphadot", "--method",
                "integral", "--time-method", "DUAL_TIME")
        check(cid in r.stdout and hb.id not in r.stdout and " DT " in r.stdout,
              f"CLI query --time-method DUAL_TIME:\n{r.stdout}")
        # Neither case is SA-comp: the correction filters them both out, and
        # its absence keeps them.
        check(not c.query(names=["Cm_q_plus_alphadot"],
                          sa_compressibility_correction=True)
              and all(not r.sa_compressibility_correction for r in rows)
              and len(c.query(names=["Cm_q_plus_alphadot"],
                              sa_compressibility_correction=False))
              == len(c.query(names=["Cm_q_plus_alphadot"])) > 0,
              "sa_compressibility_correction query")
        r = cli(addr, "query", "--name", "Cm_q_plus_alphadot", "--sa-comp",
                "true")
        check(cid not in r.stdout and hb.id not in r.stdout,
              f"CLI query --sa-comp true:\n{r.stdout}")
        cli(addr, "cancel", cid, expect=2)
        cli(addr, "show", "c-999999", expect=2)
        r = cli(addr, "health")
        check("SERVING" in r.stdout, "CLI health")
        status = d.terminate()
        check(status == 0, f"dynderivd exited {status} on SIGTERM")
    print("service e2e: OK")


if __name__ == "__main__":
    main()
