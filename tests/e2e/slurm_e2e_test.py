#!/usr/bin/env python3
"""The Slurm executor on a real one-node cluster (issue 19).

deploy/slurm/cluster.sh brings up munged, slurmctld and slurmd on loopback
in the scratch folder. One daemon with the local executor computes the
reference derivatives; one with the Slurm executor then runs the same
specs as batch jobs and must show:

* 8 cases run as Slurm jobs (sacct lists them, named for their cases,
  with 1 CPU each) and their derivatives are bit for bit the local ones;
* scancel from outside the daemon ends the case CANCELLED, the reason in
  its events;
* the daemon killed with SIGKILL while jobs run: the jobs keep running,
  the restarted daemon follows them (no second job, no second start),
  their samples are contiguous with no duplicates and their derivatives
  the local ones;
* a job killed by its time limit (1 minute here) resumes from its
  checkpoint in a new job and ends with the uninterrupted derivatives;
* a worker call with a missing or wrong token, or another case's token, is
  refused and logged, and nothing of it is stored.

    slurm_e2e_test.py DYNDERIVD DYNDERIV CLUSTER_SH SCRATCH

Exits 77 (skipped) where Slurm's programs are not installed, unless
DYNDERIV_REQUIRE_SLURM=1 (CI sets it: there a missing install must fail).
"""
import os
import re
import shutil
import signal
import socket
import sqlite3
import subprocess
import sys
import threading
import time

from daemon_harness import (Daemon, check, check_contiguous, derivative_map,
                            fail, tiny_case, wait_for)

DAEMON, CLI, CLUSTER, SCRATCH = (sys.argv[1], sys.argv[2], sys.argv[3],
                                 sys.argv[4] + "/slurm_e2e")

# About 95 s on one free core: past the one-minute limit and Slurm's
# 30 s between time-limit checks, so its first job is killed by Slurm and
# a later one resumes from a checkpoint.
LONG = tiny_case(name="slurm time limit", identification__max_cycles=130,
                 numerics__checkpoint_interval=16)
# About 12 s: still running while the daemon is killed and restarted.
MEDIUM = [tiny_case(name=f"slurm restart {i}", identification__max_cycles=16,
                    motion__pitch__amplitude_deg=1 + 0.25 * i)
          for i in range(2)]
SHORT = [tiny_case(name=f"slurm batch {i}",
                   motion__pitch__amplitude_deg=0.5 + 0.125 * i)
         for i in range(8)]
# Cancelled from outside while it runs.
CANCELLED = tiny_case(name="slurm scancel", identification__max_cycles=200)


def slurm(*args):
    return subprocess.run(list(args), capture_output=True, text=True,
                          timeout=60)


def messages(client, cid):
    """Every notice in a finished case's event log."""
    return [e.message for e in client.watch(cid) if e.message]


def first_job_id(client, cid, scratch=SCRATCH + "/daemon", timeout=60):
    """The job id of the case's first submission, once it is made."""
    def look():
        c = client.get(cid)
        if c.state == "QUEUED":
            return None
        db = sqlite3.connect(scratch + "/dynderiv.db")
        row = db.execute("SELECT job_id FROM cluster_jobs WHERE case_id = ?",
                         (int(cid[2:]),)).fetchone()
        db.close()
        return row[0] if row else None
    return wait_for(look, timeout, f"a Slurm job for {cid}")


def stored_steps(cid):
    db = sqlite3.connect(SCRATCH + "/daemon/dynderiv.db")
    n = db.execute("SELECT COUNT(*) FROM samples WHERE case_id = ?",
                   (int(cid[2:]),)).fetchone()[0]
    db.close()
    return n


def squeue_state(job):
    out = slurm("squeue", "--noheader", "--states=all", f"--jobs={job}",
                "--format=%T").stdout.strip()
    return out


class References(threading.Thread):
    """Derivatives of every spec from the local executor, computed beside
    the Slurm daemons' runs: the long case on one worker from the start
    (it takes as long on either executor), the others on the second."""

    def __init__(self):
        super().__init__(daemon=True)
        self.values = {}
        self.error = None
        self.others_done = threading.Event()

    def run(self):
        try:
            local = Daemon(DAEMON, SCRATCH + "/local", workers=2).start()
            c = local.client()
            long_id = c.submit(LONG).id
            ids = [c.submit(s).id for s in MEDIUM + SHORT]
            for key, cid in list(enumerate(ids)) + [("long", long_id)]:
                final = c.wait(cid, timeout=900)
                if final.state != "SUCCEEDED":
                    raise RuntimeError(f"local {cid} ended {final.state}: "
                                       f"{final.error}")
                self.values[key] = derivative_map(c.derivatives(cid))
                if len(self.values) == len(ids):
                    self.others_done.set()
            local.terminate()
        except Exception as e:  # reported on the main thread
            self.error = e
        finally:
            self.others_done.set()

    def medium_and_short(self):
        self.others_done.wait(timeout=900)
        n = len(MEDIUM) + len(SHORT)
        check(all(i in self.values for i in range(n)),
              f"the local executor's references failed: {self.error}")
        values = [self.values[i] for i in range(n)]
        return values[:len(MEDIUM)], values[len(MEDIUM):]

    def long(self):
        self.join(timeout=900)
        check("long" in self.values,
              f"the local executor's long reference failed: {self.error}")
        return self.values["long"]


def check_same(values, reference, what, exact=True):
    check(values.keys() == reference.keys(), f"{what}: other derivatives")
    diff = max(abs(values[k] - reference[k]) for k in values)
    if exact:
        check(all(values[k] == reference[k] for k in values),
              f"{what}: derivatives differ from the local executor's by "
              f"{diff} (must be bit for bit)")
    else:
        check(diff <= 1e-10, f"{what}: derivatives differ by {diff}")
    return diff


def main():
    if not all(shutil.which(t) for t in ("munged", "slurmctld", "slurmd",
                                          "sbatch")):
        if os.environ.get("DYNDERIV_REQUIRE_SLURM") == "1":
            fail("Slurm is not installed (apt-get install munge slurmctld "
                 "slurmd slurm-client)")
        print("skipped: Slurm is not installed")
        sys.exit(77)
    shutil.rmtree(SCRATCH, ignore_errors=True)
    os.makedirs(SCRATCH)
    cluster = SCRATCH + "/cluster"
    # Four job slots on whatever cores there are: the time-limit job, the
    # two restart jobs and one more run side by side.
    up = subprocess.run([CLUSTER, "up", cluster], capture_output=True,
                        text=True, timeout=120,
                        env=dict(os.environ, CPUS="4"))
    check(up.returncode == 0, f"cluster.sh up failed:\n{up.stdout}{up.stderr}")
    os.environ["SLURM_CONF"] = cluster + "/slurm.conf"

    # A hang ends the test here, with the cluster taken down, rather than
    # at ctest's timeout with jobs left running.
    def timed_out(*_):
        raise TimeoutError("the Slurm e2e test ran past 540 s")
    signal.signal(signal.SIGALRM, timed_out)
    signal.alarm(540)
    try:
        run(os.environ["SLURM_CONF"])
    finally:
        subprocess.run([CLUSTER, "down", cluster], timeout=120)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def slurm_config(**time_limit):
    # The worker service keeps its address across a restart: the running
    # jobs hold it.
    return {"executor": "slurm",
            "slurm": {"worker_command": CLI, "poll_interval_s": 1,
                      "partition": "debug", "retry_limit": 5,
                      "worker_listen": f"127.0.0.1:{free_port()}",
                      "time_limit": time_limit}}


def run(slurm_conf):
    references = References()
    references.start()
    # The time-limit case has a daemon of its own, whose jobs get one
    # minute; the main daemon's jobs get their estimate (at least 10).
    timed = Daemon(DAEMON, SCRATCH + "/timed",
                   extra=slurm_config(min_minutes=1, max_minutes=1)).start()
    long_id = timed.client().submit(LONG).id
    long_job = first_job_id(timed.client(), long_id, SCRATCH + "/timed")

    d = Daemon(DAEMON, SCRATCH + "/daemon", extra=slurm_config()).start()
    c = d.client()

    # 8 cases as Slurm jobs, bit for bit the local executor's.
    short_ids = [c.submit(s).id for s in SHORT]
    ref_medium, ref_short = references.medium_and_short()
    for i, cid in enumerate(short_ids):
        final = c.wait(cid, timeout=600)
        check(final.state == "SUCCEEDED",
              f"{cid} ended {final.state}: {final.error}")
        check_same(derivative_map(c.derivatives(cid)), ref_short[i], cid)
        check_contiguous(c.history(cid), cid)
    # Slurm's accounting lists the jobs: names, CPUs, final states (from
    # the controller's memory where the cluster keeps no accounting).
    accounted = slurm("sacct", "--noheader", "--parsable2", "--allocations",
                      "--format=JobID,JobName%60,AllocCPUS,State")
    if accounted.returncode == 0:
        listed, tool = accounted.stdout, "sacct"
    else:
        check(os.environ.get("DYNDERIV_REQUIRE_SLURM") != "1",
              f"sacct fails on the test cluster: {accounted.stderr}")
        listed = slurm("squeue", "--noheader", "--states=all",
                       "--format=%i|%j|%C|%T").stdout
        tool = "squeue (no accounting here)"
    for cid in short_ids:
        m = re.search(rf"^(\d+)\|dynderiv-{cid}-slurm-batch-\d\|1\|COMPLETED$",
                      listed, re.M)
        check(m, f"{tool} does not list {cid}'s job as COMPLETED with 1 CPU:"
              f"\n{listed}")
    print(f"8 cases ran as Slurm jobs ({tool} lists them, named for their "
          "cases, 1 CPU each, COMPLETED); derivatives bit for bit the local "
          "executor's")

    # scancel from outside, and refused workers while the case runs.
    cancelled = c.submit(CANCELLED).id
    job = first_job_id(c, cancelled)
    wait_for(lambda: stored_steps(cancelled) > 5, 120, "the scancel case runs")
    check_refused_workers(d, cancelled)
    r = slurm("scancel", job)
    check(r.returncode == 0, f"scancel {job}: {r.stderr}")
    final = c.wait(cancelled, timeout=120)
    check(final.state == "CANCELLED", f"scancel: {cancelled} ended "
          f"{final.state}")
    check("cancelled outside dynderivd" in final.error,
          f"scancel: the reason is not given: {final.error!r}")
    print(f"scancel of job {job}: {cancelled} CANCELLED ({final.error})")

    # SIGKILL the daemon while two jobs run.
    medium_ids = [c.submit(s).id for s in MEDIUM]
    medium_jobs = [first_job_id(c, cid) for cid in medium_ids]
    for cid in medium_ids:
        wait_for(lambda: stored_steps(cid) > 8, 120, f"{cid} reports steps")
    d.kill()
    db = sqlite3.connect(SCRATCH + "/daemon/dynderiv.db")
    states = [db.execute("SELECT state FROM cases WHERE id = ?",
                         (int(cid[2:]),)).fetchone()[0] for cid in medium_ids]
    db.close()
    check(states == [2, 2], f"the restart cases were not both RUNNING when "
          f"the daemon was killed: states {states}")
    time.sleep(2)
    for job in medium_jobs:
        check(squeue_state(job) in ("RUNNING", "COMPLETING", "COMPLETED"),
              f"job {job} did not outlive the daemon: {squeue_state(job)}")
    d.start()
    c = d.client()
    for i, cid in enumerate(medium_ids):
        final = c.wait(cid, timeout=600)
        check(final.state == "SUCCEEDED",
              f"after kill -9: {cid} ended {final.state}: {final.error}")
        check_contiguous(c.history(cid), f"after kill -9, {cid}")
        notes = messages(c, cid)
        check(sum("submitted to Slurm" in m for m in notes) == 1 and
              sum(m.startswith("running on") for m in notes) == 1,
              f"after kill -9: {cid} was started again: {notes}")
        check(any("following Slurm job" in m for m in notes),
              f"after kill -9: {cid} was not adopted: {notes}")
        check_same(derivative_map(c.derivatives(cid)), ref_medium[i],
                   f"after kill -9, {cid}")
    print("daemon killed while 2 jobs ran: the jobs ran on, the restarted "
          "daemon followed them, samples contiguous, derivatives bit for bit")

    # The time limit: job 1 TIMEOUT, a later one resumes from the
    # checkpoint.
    check_cleaned_up(SCRATCH + "/daemon")
    check(d.terminate() == 0, "slurm daemon exit")
    c = timed.client()
    final = c.wait(long_id, timeout=900)
    check(final.state == "SUCCEEDED",
          f"time limit: {long_id} ended {final.state}: {final.error}")
    notes = messages(c, long_id)
    check(any(f"after Slurm job {long_job} ended TIMEOUT" in m
              for m in notes), f"time limit: no TIMEOUT resubmission: {notes}")
    resumed = [m for m in notes if "resuming from the checkpoint at step" in m]
    check(resumed, f"time limit: the new job did not resume: {notes}")
    check_contiguous(c.history(long_id), "time limit")
    diff = check_same(derivative_map(c.derivatives(long_id)), references.long(),
                      "time limit", exact=False)
    print(f"job {long_job} killed by its time limit; {resumed[0]}; "
          f"derivatives within {diff:.1e} of the uninterrupted run")
    check_cleaned_up(SCRATCH + "/timed")
    check(timed.terminate() == 0, "time-limit daemon exit")
    print("slurm e2e: OK")


def check_cleaned_up(scratch):
    """The job files (script, token, output, checkpoint) of cases that
    succeeded or were cancelled are removed once their jobs end."""
    cases = scratch + "/data/cases"

    def left():
        return os.listdir(cases) if os.path.isdir(cases) else []
    deadline = time.monotonic() + 20
    while left() and time.monotonic() < deadline:
        time.sleep(0.2)
    check(not left(), f"job files left behind in {cases}: {left()}")


def check_refused_workers(d, long_id):
    import grpc
    from dynderiv.v1 import worker_pb2, worker_pb2_grpc
    token_file = f"{SCRATCH}/daemon/data/cases/{long_id}/worker_token"
    wait_for(lambda: os.path.exists(token_file), 30, "the worker token")
    token = open(token_file).read().strip()
    stub = worker_pb2_grpc.WorkerServiceStub(
        grpc.insecure_channel(worker_address(d)))
    bogus = worker_pb2.ReportRequest(case_id=long_id, sequence=10 ** 9)
    bogus.samples.add(step=999999, t=1.0)
    other = "c-" + str(int(long_id[2:]) + 1000).zfill(6)
    for what, metadata, request, code in [
            ("no token", [], bogus, grpc.StatusCode.UNAUTHENTICATED),
            ("a wrong token", [("authorization", "Bearer " + "0" * 64)],
             bogus, grpc.StatusCode.UNAUTHENTICATED),
            ("another case's token", [("authorization", "Bearer " + token)],
             worker_pb2.ReportRequest(case_id=other, sequence=10 ** 9,
                                      samples=bogus.samples),
             grpc.StatusCode.PERMISSION_DENIED)]:
        try:
            stub.Report(request, metadata=metadata, timeout=10)
            fail(f"a worker with {what} was not refused")
        except grpc.RpcError as e:
            check(e.code() == code, f"{what}: {e.code()} instead of {code}")
    db = sqlite3.connect(SCRATCH + "/daemon/dynderiv.db")
    n = db.execute("SELECT COUNT(*) FROM samples WHERE step = 999999"
                   ).fetchone()[0]
    db.close()
    check(n == 0, "a refused worker's sample was stored")
    # The daemon logs before it answers, but the harness reads its stderr
    # on a thread of its own: wait for the lines rather than race them.
    wait_for(lambda: "".join(d.log).count("worker refused") >= 3, 10,
             "the refused workers' log lines")
    print("workers with no token, a wrong token or another case's token: "
          "refused, logged, nothing stored")


def worker_address(d):
    m = re.search(r"worker service for Slurm jobs on (\S+)", "".join(d.log))
    check(m, "no worker service address in the log")
    return m.group(1)


if __name__ == "__main__":
    main()
