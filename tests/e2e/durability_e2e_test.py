#!/usr/bin/env python3
"""The daemon survives kill -9 and drains on SIGTERM (issue: the service).

A reference case runs uninterrupted. The same spec (forced) is then killed
with SIGKILL mid-run and the daemon restarted: the case resumes from its
checkpoint, completes, its samples are contiguous by step with no
duplicates, and its history and derivatives equal the reference's to
1e-10. Then the same with SIGTERM: the daemon checkpoints, requeues, exits
0, and the case completes after the restart.

    durability_e2e_test.py DYNDERIVD SCRATCH
"""
import shutil
import sqlite3
import sys

from daemon_harness import (Daemon, check, check_contiguous, derivative_map,
                            fail, tiny_case, wait_for)

DAEMON, SCRATCH = sys.argv[1], sys.argv[2] + "/durability_e2e"


def step_of(client, cid):
    c = client.get(cid)
    return (c.progress.step if c.progress else 0), c.state


def compare(reference, client, cid, what):
    final = client.wait(cid, timeout=300)
    check(final.state == "SUCCEEDED", f"{what}: ended {final.state}: "
          f"{final.error}")
    history = client.history(cid)
    check_contiguous(history, what)
    ref_history, ref_values = reference
    check(len(history) == len(ref_history),
          f"{what}: {len(history)} samples, the reference has "
          f"{len(ref_history)}")
    worst = 0.0
    for name, values in ref_history.channels.items():
        for a, b in zip(values, history[name]):
            worst = max(worst, abs(a - b))
    check(worst <= 1e-10, f"{what}: history differs by {worst}")
    values = derivative_map(client.derivatives(cid))
    check(values.keys() == ref_values.keys(), f"{what}: other derivatives")
    diff = max(abs(values[k] - ref_values[k]) for k in values)
    check(diff <= 1e-10, f"{what}: derivatives differ by {diff}")
    events = list(client.watch(cid))
    seqs = [e.sequence for e in events]
    check(seqs == list(range(1, len(seqs) + 1)),
          f"{what}: event sequences not contiguous across the restart")
    check(any("resuming from the checkpoint" in (e.message or "")
              for e in events), f"{what}: no resume notice in the event log")
    print(f"{what}: {len(history)} contiguous samples, history and "
          f"{len(values)} derivatives within {max(worst, diff):.1e} of the "
          f"uninterrupted run")


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    spec = tiny_case(name="durability")
    d = Daemon(DAEMON, SCRATCH).start()
    c = d.client()
    ref = c.submit(spec)
    c.wait(ref.id, timeout=300)
    reference = (c.history(ref.id), derivative_map(c.derivatives(ref.id)))
    check(reference[1], "the reference run has no derivatives")

    # kill -9 mid-run.
    crashed = c.submit(spec, force=True).id
    wait_for(lambda: step_of(c, crashed)[0] >= 44, 120, "step 44")
    d.kill()
    db = sqlite3.connect(str(d.scratch / "dynderiv.db"))
    stored = db.execute("SELECT COUNT(*), MAX(step) FROM samples WHERE "
                        "case_id = ?", (int(crashed[2:]),)).fetchone()
    state = db.execute("SELECT state FROM cases WHERE id = ?",
                       (int(crashed[2:]),)).fetchone()[0]
    db.close()
    check(state == 2, f"killed case is in state {state} in the store, not "
          "RUNNING")
    print(f"killed at {stored[0]} stored samples (last step {stored[1]})")
    d.start()
    compare(reference, d.client(), crashed, "after kill -9")

    # SIGTERM drain mid-run.
    c = d.client()
    drained = c.submit(spec, force=True).id
    wait_for(lambda: step_of(c, drained)[0] >= 50, 120, "step 50")
    status = d.terminate()
    check(status == 0, f"dynderivd exited {status} after SIGTERM")
    log = "".join(d.log)
    check("checkpointed and requeued" in log, "drain did not requeue:\n" + log)
    db = sqlite3.connect(str(d.scratch / "dynderiv.db"))
    state = db.execute("SELECT state FROM cases WHERE id = ?",
                       (int(drained[2:]),)).fetchone()[0]
    db.close()
    check(state == 1, f"drained case is in state {state}, not QUEUED")
    d.start()
    compare(reference, d.client(), drained, "after SIGTERM drain")
    check(d.terminate() == 0, "second SIGTERM")
    print("durability e2e: OK")


if __name__ == "__main__":
    main()
