#!/usr/bin/env python3
"""A full disk and a read-only store (issue: soak and fuzz).

The daemon's database and data directory live on a small tmpfs of their
own. A case is running when the disk fills up (a filler file takes every
free byte): its next sample batch or checkpoint fails. The case must end
with the reason (FAILED naming the full disk, or requeued), the store must
stay intact (PRAGMA integrity_check, the earlier case's data unchanged),
and the daemon must keep serving reads. With the space back, the same spec
runs to the same numbers as before. Then, with the filesystem remounted
read-only, a daemon refuses to start and says why; nothing stored is lost.

Needs root (mount -t tmpfs), as CI's machine has.

    disk_full_e2e_test.py DYNDERIVD SCRATCH
"""
import pathlib
import shutil
import sqlite3
import subprocess
import sys

from daemon_harness import (Daemon, DynderivError, check, derivative_map,
                            tiny_case, wait_for)

DAEMON, SCRATCH = sys.argv[1], pathlib.Path(sys.argv[2]) / "disk_full_e2e"
FS_MB = 16


def mount(fs, *options):
    r = subprocess.run(["mount", "-t", "tmpfs", "-o",
                        ",".join((f"size={FS_MB}m",) + options), "tmpfs",
                        str(fs)], capture_output=True, text=True)
    if r.returncode != 0:
        # ctest reports exit 77 as "Skipped" (SKIP_RETURN_CODE), not passed.
        print(f"SKIPPED: cannot mount a {FS_MB} MB tmpfs at {fs} (this test "
              f"needs root): {r.stderr.strip()}", flush=True)
        sys.exit(77)


def remount(fs, mode):
    r = subprocess.run(["mount", "-o", f"remount,{mode}", str(fs)],
                       capture_output=True, text=True)
    check(r.returncode == 0, f"remount {mode}: {r.stderr}")


def fill(fs):
    """Takes every free byte of the filesystem; returns the filler."""
    filler = fs / "filler"
    block = b"\0" * (1 << 16)
    with open(filler, "wb", buffering=0) as f:
        try:
            while True:
                f.write(block)
        except OSError:
            pass
        try:
            while True:
                f.write(b"\0" * 512)
        except OSError:
            pass
    return filler


def integrity(db):
    conn = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    try:
        return conn.execute("PRAGMA integrity_check").fetchone()[0]
    finally:
        conn.close()


def main():
    subprocess.run(["umount", str(SCRATCH / "fs")], capture_output=True)
    shutil.rmtree(SCRATCH, ignore_errors=True)
    fs = SCRATCH / "fs"
    fs.mkdir(parents=True)
    mount(fs)
    try:
        run(fs)
    finally:
        subprocess.run(["umount", "-l", str(fs)], capture_output=True)
    print("disk full e2e: OK")


def run(fs):
    d = Daemon(DAEMON, SCRATCH, extra={"db": str(fs / "dynderiv.db"),
                                       "data_dir": str(fs / "data")})
    d.start()
    c = d.client()
    spec = tiny_case(name="disk full", numerics__checkpoint_interval=4)
    first = c.wait(c.submit(spec).id, timeout=300)
    check(first.state == "SUCCEEDED", f"first run {first.state}")
    reference = (c.history(first.id), derivative_map(c.derivatives(first.id)))

    # The disk fills up under a running case.
    cid = c.submit(spec, force=True).id
    wait_for(lambda: (c.get(cid).progress or None) and
             c.get(cid).progress.step >= 10, 120, "step 10")
    filler = fill(fs)
    # Its next sample batch or checkpoint fails; so does recording that, and
    # the worker keeps trying.
    wait_for(lambda: f"{cid}: cannot record the outcome" in "".join(d.log),
             120, "the run to stop on the full disk")
    # Reads go on, and the earlier case is intact.
    check(c.health() == "SERVING", "not serving on a full disk")
    check(derivative_map(c.derivatives(first.id)) == reference[1],
          "the stored derivatives changed")
    check(c.history(first.id).channels == reference[0].channels,
          "the stored history changed")
    check(any(x.id == first.id for x in c.list()), "list lost a case")
    try:
        c.submit(tiny_case(name="on a full disk", flow={"mach": 2.5}))
        refused = ""
    except DynderivError as e:
        refused = f"{e.code}: {e.message}"
    # Space back: the outcome lands, with the reason.
    filler.unlink()
    final = c.wait(cid, timeout=120)
    check(final.state == "FAILED" and "full" in final.error,
          f"after a full disk the case is {final.state}: {final.error!r}")
    print(f"full disk: the running case {final.state} ({final.error}); a "
          f"new submit meanwhile: {refused or 'accepted'}")
    # The same spec runs to the same numbers; the store is sound.
    again = c.wait(c.submit(spec, force=True).id, timeout=300)
    check(again.state == "SUCCEEDED", f"after the space came back: "
          f"{again.state} {again.error}")
    check(derivative_map(c.derivatives(again.id)) == reference[1],
          "derivatives after a full disk differ from the first run")
    check(integrity(fs / "dynderiv.db") == "ok", "integrity_check failed")

    # A read-only store (a filesystem remounted ro, a restored backup): the
    # daemon refuses to start, saying why, and the store is untouched.
    check(d.terminate() == 0, "SIGTERM")
    remount(fs, "ro")
    try:
        r = subprocess.run([DAEMON, "--config", str(d.config_path)],
                           capture_output=True, text=True, timeout=60)
        check(r.returncode != 0, "dynderivd started on a read-only store")
        check("read-only" in r.stderr.lower() or "readonly" in
              r.stderr.lower(), f"the refusal gives no reason: {r.stderr}")
        print("read-only store: dynderivd refuses to start: "
              + r.stderr.strip().splitlines()[-1])
    finally:
        remount(fs, "rw")
    d.start()
    c = d.client()
    check(derivative_map(c.derivatives(first.id)) == reference[1],
          "data lost after the read-only start")
    check(integrity(fs / "dynderiv.db") == "ok", "integrity after read-only")
    check(d.terminate() == 0, "SIGTERM")


if __name__ == "__main__":
    main()
