#!/usr/bin/env python3
"""The store under other processes (issue: soak and fuzz).

* Two daemons, one store: a second dynderivd on the same database (or the
  same data directory) is refused at start, naming the path and the pid of
  the one running, and the first keeps serving; after a kill -9 of the
  first, a new one starts at once (no stale lock).
* An external write lock: a process (a `sqlite3` shell, a backup) holds
  the database's write lock longer than the daemon's busy timeout while a
  case writes its samples. The daemon waits and retries; the case
  completes with every sample, identical to an undisturbed run.

    store_safety_e2e_test.py DYNDERIVD SCRATCH
"""
import json
import shutil
import sqlite3
import subprocess
import sys
import time

from daemon_harness import (Daemon, check, check_contiguous, derivative_map,
                            tiny_case, wait_for)

DAEMON, SCRATCH = sys.argv[1], sys.argv[2] + "/store_safety_e2e"
HOLD_S = 12  # past the 10 s busy timeout of server/sqlite_db.cc


def second_daemon_refused(d, config_changes, what):
    config = json.loads(d.config_path.read_text())
    config.update(config_changes)
    path = d.scratch / "second.json"
    path.write_text(json.dumps(config))
    r = subprocess.run([DAEMON, "--config", str(path)], capture_output=True,
                       text=True, timeout=30)
    check(r.returncode != 0, f"{what}: a second daemon started")
    pid = str(d.process.pid)
    check("in use by another dynderivd" in r.stderr and f"pid {pid}" in
          r.stderr, f"{what}: the refusal does not say who holds it:\n"
          f"{r.stderr}")
    return r.stderr


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    d = Daemon(DAEMON, SCRATCH).start()
    c = d.client()
    db = str(d.scratch / "dynderiv.db")
    text = second_daemon_refused(d, {}, "same db and data_dir")
    check(db in text, f"the refusal does not name {db}: {text}")
    text = second_daemon_refused(
        d, {"db": str(d.scratch / "other.db")}, "same data_dir")
    check(str(d.scratch / "data") in text, f"no data_dir named: {text}")
    check(c.health() == "SERVING", "the first daemon stopped serving")
    d.kill()
    d.start()  # no stale lock after kill -9
    c = d.client()

    # The reference, undisturbed.
    spec = tiny_case(name="store safety")
    ref = c.wait(c.submit(spec).id, timeout=300)
    reference = (c.history(ref.id), derivative_map(c.derivatives(ref.id)))

    # The same case with the write lock taken from outside mid-run.
    cid = c.submit(spec, force=True).id
    wait_for(lambda: (c.get(cid).progress or None) and
             c.get(cid).progress.step >= 20, 120, "step 20")
    holder = sqlite3.connect(db, timeout=30, isolation_level=None)
    holder.execute("BEGIN IMMEDIATE")
    held_at = c.get(cid).progress.step
    time.sleep(HOLD_S)
    during = c.get(cid).progress.step  # reads go on under the write lock
    holder.execute("COMMIT")
    holder.close()
    final = c.wait(cid, timeout=300)
    check(final.state == "SUCCEEDED", f"ended {final.state}: {final.error}")
    log = "".join(d.log)
    check("another process holds the write lock" in log,
          "the daemon never waited on the lock:\n" + log[-3000:])
    history = c.history(cid)
    check_contiguous(history, "under an external lock")
    ref_history, ref_values = reference
    check(len(history) == len(ref_history),
          f"{len(history)} samples, the reference has {len(ref_history)}")
    worst = max(abs(a - b) for name, values in ref_history.channels.items()
                for a, b in zip(values, history[name]))
    check(worst == 0.0, f"history differs by {worst}")
    check(derivative_map(c.derivatives(cid)) == ref_values,
          "derivatives differ from the undisturbed run")
    check(d.terminate() == 0, "SIGTERM")
    print(f"write lock held {HOLD_S} s from step {held_at} (step {during} "
          f"read meanwhile): {len(history)} samples, identical results")
    print("store safety e2e: OK")


if __name__ == "__main__":
    main()
