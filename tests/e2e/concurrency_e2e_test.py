#!/usr/bin/env python3
"""50 clients at once (issue: the service).

For a bounded time, 50 clients each submit cases, watch them, read them,
list and query, against a daemon with 2 workers and a queue bound of 40.
The only error allowed is RESOURCE_EXHAUSTED from the full queue. Then
every accepted case is in the store exactly once, and the daemon never
reported a busy or locked database.

    concurrency_e2e_test.py DYNDERIVD SCRATCH [SECONDS]
"""
import collections
import shutil
import sys
import threading
import time

from daemon_harness import Daemon, DynderivError, check, tiny_case

DAEMON, SCRATCH = sys.argv[1], sys.argv[2] + "/concurrency_e2e"
SECONDS = float(sys.argv[3]) if len(sys.argv) > 3 else 20.0
CLIENTS = 50


def steady(i, j):
    # Each a distinct spec (Mach differs: client i in steps of 1e-3, its
    # j-th case in steps of 1e-7, so no two clients meet below j = 10 000;
    # equal specs would rightly be one case), cheap: a steady solve.
    assert j < 10000
    return tiny_case(name=f"load {i}-{j}", motion={"steady": {}},
                     flow={"mach": 2.0 + 0.001 * i + 1e-7 * j},
                     numerics={"steady_residual_drop": 2,
                               "steady_max_iterations": 200, "threads": 1})


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    d = Daemon(DAEMON, SCRATCH, workers=2, max_queue=40).start()
    accepted, errors = [], collections.Counter()
    unexpected = []
    lock = threading.Lock()
    deadline = time.monotonic() + SECONDS

    def client_loop(i):
        c = d.client(timeout=30)
        j = 0
        while time.monotonic() < deadline:
            j += 1
            try:
                case = c.submit(steady(i, j), request_id=f"load-{i}-{j}")
                with lock:
                    accepted.append(case.id)
                for n, _ in enumerate(c.watch(case.id)):
                    if n >= 2:
                        break
                c.get(case.id)
                list(c.list(page_size=20, tags=["nothing-has-this"]))
                c.query(mach=(2.0, 2.1), names=["Cm_alpha"], page_size=50)
            except DynderivError as e:
                with lock:
                    errors[e.code] += 1
                    if e.code != "RESOURCE_EXHAUSTED":
                        unexpected.append(str(e))
                time.sleep(0.05)
        c.close()

    threads = [threading.Thread(target=client_loop, args=(i,))
               for i in range(CLIENTS)]
    start = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    elapsed = time.monotonic() - start
    check(not unexpected, f"{len(unexpected)} unexpected errors, e.g. "
          f"{unexpected[:3]}")
    check(len(accepted) >= CLIENTS, f"only {len(accepted)} cases accepted")
    c = d.client()
    stored = {x.id: x for x in c.list(page_size=1000)}
    check(len(set(accepted)) == len(accepted), "an id was handed out twice")
    missing = [x for x in accepted if x not in stored]
    check(not missing, f"{len(missing)} accepted cases are not in the store")
    check(len(stored) == len(accepted),
          f"the store holds {len(stored)} cases, {len(accepted)} accepted")
    states = collections.Counter(x.state for x in stored.values())
    check(set(states) <= {"QUEUED", "RUNNING", "SUCCEEDED"},
          f"states {dict(states)}")
    check(d.terminate() == 0, "SIGTERM after the load")
    log = "".join(d.log)
    for bad in ("SQLITE_BUSY", "database is locked", "ERROR"):
        check(bad not in log, f"the daemon logged {bad!r}:\n{log[-3000:]}")
    print(f"{CLIENTS} clients for {elapsed:.1f} s: {len(accepted)} cases "
          f"accepted, {dict(errors)} refused, states {dict(states)}")
    print("concurrency e2e: OK")


if __name__ == "__main__":
    main()
