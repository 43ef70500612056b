#!/usr/bin/env python3
"""Kill soak: dynderivd killed with SIGKILL at random moments under load
(issue: soak and fuzz).

Modelled on SQLite's crash tests (crash at random points, reopen, check
the invariants of the store) and PostgreSQL's recovery TAP tests (kill -9
the server under a client workload, restart, compare with what clients
were told was committed):

  * the daemon (2 workers) runs a stream of small forced-pitch cases from
    several client threads; each submit carries a request id and is
    retried with the same id until the daemon answers, so "accepted" means
    a SubmitCase returned OK;
  * a supervisor SIGKILLs the daemon after a random 0.05..2.5 s (so the
    kills fall on submits, sample batches, checkpoint writes,
    identification and WAL checkpoints alike) and restarts it, N times;
  * at the end: every accepted case exists exactly once and SUCCEEDED;
    its history is steps 0..n-1 with no gap or duplicate; its samples and
    derivatives equal, bit for bit, an uninterrupted run of the same spec.

    kill_soak.py DYNDERIVD SCRATCH [--kills N] [--clients C] [--seed S]
"""
import argparse
import pathlib
import random
import shutil
import socket
import sys
import threading
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "e2e"))

from daemon_harness import (Daemon, check, check_contiguous,  # noqa: E402
                            derivative_map, tiny_case)
import dynderiv_client as dc  # noqa: E402

# Four distinct specs (the moment centre changes every number), each small.
SPECS = [tiny_case(name=f"soak {x}", reference={"moment_center": {"x": x}},
                   numerics__checkpoint_interval=4)
         for x in (0.25, 0.35, 0.45, 0.55)]
RETRYABLE = (dc.UnavailableError, dc.DeadlineExceededError)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def until_answered(call, stop_at):
    """Retries a call while the daemon is down (same arguments: the request
    id makes a retried submit idempotent)."""
    while True:
        try:
            return call()
        except RETRYABLE:
            if time.monotonic() > stop_at:
                raise
            time.sleep(0.1)


class Workload:
    def __init__(self, address, clients, rng):
        self.address = address
        self.accepted = {}  # request id -> (case id, spec index)
        self.unexpected = []
        self.lock = threading.Lock()
        self.stop = threading.Event()
        self.threads = [threading.Thread(target=self.client_loop,
                                         args=(i, random.Random(rng.random())))
                        for i in range(clients)]

    def client_loop(self, i, rng):
        c = dc.Client(self.address, timeout=10)
        k = 0
        while not self.stop.is_set():
            k += 1
            which = rng.randrange(len(SPECS))
            rid = f"soak-{i}-{k}"
            try:
                case = until_answered(
                    lambda: c.submit(SPECS[which], request_id=rid,
                                     force=True),
                    time.monotonic() + 120)
                with self.lock:
                    self.accepted[rid] = (case.id, which)
                # Follow it for a while (a watch resumes across restarts).
                deadline = time.monotonic() + rng.uniform(0.2, 3.0)
                for _ in c.watch(case.id):
                    if time.monotonic() > deadline or self.stop.is_set():
                        break
            except dc.DynderivError as e:
                if not isinstance(e, RETRYABLE):
                    with self.lock:
                        self.unexpected.append(f"{rid}: {e}")
        c.close()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("daemon")
    p.add_argument("scratch")
    p.add_argument("--kills", type=int, default=10)
    p.add_argument("--clients", type=int, default=3)
    p.add_argument("--seed", type=int, default=20261217)
    args = p.parse_args()
    rng = random.Random(args.seed)
    scratch = pathlib.Path(args.scratch) / "kill_soak"
    shutil.rmtree(scratch, ignore_errors=True)
    address = f"127.0.0.1:{free_port()}"
    d = Daemon(args.daemon, scratch, workers=2, extra={"listen": address})
    d.start()
    c = dc.Client(address, timeout=30)

    # The uninterrupted references.
    references = []
    for spec in SPECS:
        case = c.wait(c.submit(spec).id, timeout=300)
        check(case.state == "SUCCEEDED", f"reference {case.state}")
        references.append((c.history(case.id),
                           derivative_map(c.derivatives(case.id))))

    load = Workload(address, args.clients, rng)
    for t in load.threads:
        t.start()
    started = time.monotonic()
    for n in range(args.kills):
        time.sleep(rng.uniform(0.05, 2.5))
        d.kill()
        d.start(timeout=60)
        print(f"kill {n + 1}/{args.kills} at {time.monotonic() - started:.1f}"
              f" s; {len(load.accepted)} cases accepted so far", flush=True)
    load.stop.set()
    for t in load.threads:
        t.join(timeout=300)
    check(not load.unexpected, f"unexpected errors: {load.unexpected[:5]}")

    # Every accepted case, exactly once, finished and identical.
    ids = [cid for cid, _ in load.accepted.values()]
    check(len(set(ids)) == len(ids), "one case id for two requests")
    deadline = time.monotonic() + 900
    stored = {x.id: x for x in c.list(page_size=1000)}
    check(len(stored) == len(ids) + len(SPECS),
          f"the store holds {len(stored)} cases; {len(ids)} accepted + "
          f"{len(SPECS)} references")
    worst_resumes = 0
    for rid, (cid, which) in sorted(load.accepted.items()):
        final = until_answered(lambda: c.wait(cid, timeout=600), deadline)
        check(final.state == "SUCCEEDED",
              f"{rid} ({cid}) ended {final.state}: {final.error}")
        history = c.history(cid)
        check_contiguous(history, f"{rid} ({cid})")
        ref_history, ref_values = references[which]
        check(len(history) == len(ref_history),
              f"{cid}: {len(history)} samples, reference {len(ref_history)}")
        for name, values in ref_history.channels.items():
            check(tuple(values) == tuple(history[name]),
                  f"{cid}: channel {name} differs from the uninterrupted run")
        check(derivative_map(c.derivatives(cid)) == ref_values,
              f"{cid}: derivatives differ from the uninterrupted run")
        resumes = sum(1 for e in c.watch(cid) if e.message and
                      "resuming from the checkpoint" in e.message)
        worst_resumes = max(worst_resumes, resumes)
    check(d.terminate() == 0, "SIGTERM at the end")
    print(f"{args.kills} kills in {time.monotonic() - started:.0f} s: "
          f"{len(ids)} accepted cases, each completed once and identical to "
          f"its uninterrupted run (up to {worst_resumes} resumes of one "
          f"case)")
    print("kill soak: OK")


if __name__ == "__main__":
    main()
