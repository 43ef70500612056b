"""Grids uploaded to a real dynderivd (issue 16).

    grid_upload_e2e_test.py DYNDERIVD DYNDERIV SCRATCH

- `dynderiv submit case.json --grid grid.cgns` runs remotely and gives the
  derivatives and loads of the same grid run locally with `dynderiv run`,
  bit for bit (one thread each);
- the same bytes are stored once; a resubmission finds the case (the spec
  names the grid by its hash) and another grid makes another case;
- an upload past limits.max_grid_bytes is RESOURCE_EXHAUSTED; a hash that
  does not match, a truncated or cancelled stream and a file that is no
  grid are refused and store nothing;
- another user cannot read, delete or run a grid without the admin role,
  and becomes an owner of the same bytes by uploading them; the read role
  and an unknown token cannot upload;
- a grid used by a queued case cannot be deleted, and the case runs from
  the stored file after a restart.
"""
import csv
import hashlib
import json
import pathlib
import shutil
import subprocess
import sys
import threading

from daemon_harness import (Daemon, DynderivError, check, fail, tiny_case,
                            wait_for)

import grpc  # noqa: E402
from dynderiv_client._stubs import service_pb2  # noqa: E402

DYNDERIVD, DYNDERIV = sys.argv[1], sys.argv[2]
SCRATCH = pathlib.Path(sys.argv[3]) / "grid_upload"
shutil.rmtree(SCRATCH, ignore_errors=True)
SCRATCH.mkdir(parents=True)

TOKENS = {"alice": ("alice-token-0123456789", "submit"),
          "bob": ("bob-token-0123456789", "submit"),
          "root": ("root-token-0123456789", "admin"),
          "carol": ("carol-token-0123456789", "read")}


def run(*args, expect=0):
    p = subprocess.run([DYNDERIV, *map(str, args)], capture_output=True,
                       text=True, timeout=300)
    if p.returncode != expect:
        fail(f"dynderiv {' '.join(map(str, args))}: exit {p.returncode}, "
             f"expected {expect}\n{p.stdout}\n{p.stderr}")
    return p


def write_json(name, doc):
    path = SCRATCH / name
    path.write_text(json.dumps(doc, indent=2))
    return path


def cgns_grid(name, **changes):
    """The tiny case's grid written as CGNS by `dynderiv grid`."""
    out = SCRATCH / name
    run("grid", write_json(f"{name}.json", tiny_case(**changes)), "--out", out,
        "--format", "cgns")
    return out / "grid.cgns"


def loaded_case(grid_field=None):
    """The tiny case on a loaded grid: the generated grid's fields go."""
    spec = tiny_case()
    spec["grid"] = {}
    if grid_field:
        spec["grid"].update(grid_field)
    return spec


def expect_error(kind, call, what, contains=""):
    try:
        call()
    except DynderivError as e:
        check(type(e).__name__ == kind,
              f"{what}: {type(e).__name__} ({e}), expected {kind}")
        check(contains in str(e), f"{what}: {e!s} lacks {contains!r}")
        return e
    fail(f"{what}: accepted, expected {kind}")


def raw_upload(client, header, chunks):
    """UploadGrid with a header and chunks as given (corrupt on purpose)."""
    def messages():
        yield service_pb2.UploadGridRequest(header=header)
        for c in chunks:
            yield service_pb2.UploadGridRequest(chunk=c)
    return client._stub.UploadGrid(messages(), metadata=client._metadata)


def stored_files(daemon_dir):
    grids = daemon_dir / "data" / "grids"
    return sorted(p.name for p in grids.iterdir()) if grids.exists() else []


# --------------------------------------------------------------- local run
grid = cgns_grid("g")
data = grid.read_bytes()
sha = hashlib.sha256(data).hexdigest()
local_case = write_json("local.json",
                        loaded_case({"cgns_file": str(grid)}))
run("run", local_case, "--out", SCRATCH / "local", "--quiet", "--threads", 1)
local = json.loads((SCRATCH / "local" / "result.json").read_text())
local_derivatives = {(d["name"], d["method"]): d["value"]
                     for d in local["derivatives"]}
check(local_derivatives, "the local run identified no derivatives")
with open(SCRATCH / "local" / "history.csv") as f:
    local_cm = [float(row["Cm"]) for row in csv.DictReader(
        line for line in f if not line.startswith("#"))]

remote_case = write_json("remote.json", loaded_case())
with Daemon(DYNDERIVD, SCRATCH / "daemon", tokens=TOKENS,
            limits={"max_grid_bytes": 3 * len(data)}) as d:
    alice = d.client(TOKENS["alice"][0])
    bob = d.client(TOKENS["bob"][0])
    root = d.client(TOKENS["root"][0])
    base = ["--server", d.address, "--token", TOKENS["alice"][0]]

    # ------------------------------------------------ submit --grid, run
    p = run("submit", remote_case, "--grid", grid, "--wait", "--json", *base)
    first = json.JSONDecoder().raw_decode(p.stdout)[0]
    case_id = first["case"]["id"]
    check(first["case"]["spec"]["grid"]["uploaded_grid"] == sha,
          f"the case names {first['case']['spec']['grid']}, not {sha}")
    check("uploaded" in p.stderr, f"no upload reported: {p.stderr}")
    c = alice.get(case_id)
    check(c.state == "SUCCEEDED", f"{case_id} {c.state}: {c.error}")
    remote = {(r.name, r.method): r.value for r in alice.derivatives(case_id)}
    for key, value in local_derivatives.items():
        check(key in remote, f"remote run lacks {key}")
        check(abs(remote[key] - value) <= 1e-12 * max(1.0, abs(value)),
              f"{key}: remote {remote[key]!r}, local {value!r}")
    remote_cm = alice.history(case_id, channels=["Cm"]).channels["Cm"]
    check(len(remote_cm) == len(local_cm), "history lengths differ")
    worst = max(abs(a - b) for a, b in zip(remote_cm, local_cm))
    check(worst <= 1e-12, f"Cm histories differ by {worst}")
    print(f"remote = local: {len(remote)} derivatives, {len(remote_cm)} "
          f"steps of Cm to {worst:.1e}")

    # ------------------------------------------------ once, and dedup
    check(stored_files(SCRATCH / "daemon") == [f"{sha}.cgns"],
          f"stored: {stored_files(SCRATCH / 'daemon')}")
    # The case file naming its own grid file uploads it too.
    p = run("submit", local_case, "--json", *base)
    again = json.JSONDecoder().raw_decode(p.stdout)[0]
    check(again["existing"] and again["case"]["id"] == case_id,
          f"same spec and grid, new case: {again}")
    check("stored already" in p.stderr, f"not found stored: {p.stderr}")
    other = cgns_grid("g2", grid__normal=22)
    p = run("submit", remote_case, "--grid", other, "--json", *base)
    second = json.JSONDecoder().raw_decode(p.stdout)[0]
    check(not second.get("existing", False),
          "another grid found the first grid's case")
    alice.cancel(second["case"]["id"])
    check(len(alice.grids()) == 2, f"alice holds {alice.grids()}")

    # ------------------------------------------------ refused uploads
    before = stored_files(SCRATCH / "daemon")
    big = SCRATCH / "big.cgns"
    big.write_bytes(data * 4)
    expect_error("ResourceExhaustedError", lambda: alice.upload_grid(big),
                 "an upload past max_grid_bytes", "max_grid_bytes")
    Header = service_pb2.UploadGridRequest.Header
    chunks = [data[i:i + 4096] for i in range(0, len(data), 4096)]
    cases = [
        ("a wrong hash",
         Header(name="g.cgns", format=service_pb2.CGNS, size_bytes=len(data),
                sha256="0" * 64), chunks, "header.sha256"),
        ("a truncated stream",
         Header(name="g.cgns", format=service_pb2.CGNS,
                size_bytes=len(data) + 100, sha256=sha), chunks, "truncated"),
        ("more bytes than the header says",
         Header(name="g.cgns", format=service_pb2.CGNS,
                size_bytes=len(data) - 100, sha256=sha), chunks,
         "more bytes"),
        ("a file that is no grid",
         Header(name="junk.cgns", format=service_pb2.CGNS, size_bytes=1000,
                sha256=hashlib.sha256(b"x" * 1000).hexdigest()),
         [b"x" * 1000], "does not load as a CGNS grid"),
        ("a CGNS file sent as Plot3D",
         Header(name="g.xyz", format=service_pb2.PLOT3D, size_bytes=len(data),
                sha256=sha), chunks, "does not load as a Plot3D grid"),
        ("a bad name", Header(name="a/b", format=service_pb2.CGNS,
                              size_bytes=len(data), sha256=sha), chunks,
         "header.name"),
    ]
    for what, header, body, contains in cases:
        try:
            raw_upload(alice, header, body)
            fail(f"{what}: accepted")
        except grpc.RpcError as e:
            check(e.code() == grpc.StatusCode.INVALID_ARGUMENT,
                  f"{what}: {e.code()} {e.details()}")
            check(contains in e.details(), f"{what}: {e.details()}")
    # A stream the client cancels half-way.
    hold = threading.Event()

    def cancelled_messages():
        yield service_pb2.UploadGridRequest(header=Header(
            name="g.cgns", format=service_pb2.CGNS, size_bytes=len(data),
            sha256=sha))
        yield service_pb2.UploadGridRequest(chunk=chunks[0])
        hold.wait(30)
    future = alice._stub.UploadGrid.future(cancelled_messages(),
                                           metadata=alice._metadata)
    wait_for(lambda: any(n.startswith(".upload-")
                         for n in stored_files(SCRATCH / "daemon")),
             10, "the cancelled upload's temporary file")
    future.cancel()
    hold.set()
    wait_for(lambda: stored_files(SCRATCH / "daemon") == before, 10,
             "the cancelled upload to leave nothing behind")
    check(len(alice.grids()) == 2, "a refused upload was stored")
    print("refused uploads stored nothing:", stored_files(SCRATCH / "daemon"))

    # ------------------------------------------------ roles
    expect_error("PermissionDeniedError",
                 lambda: d.client(TOKENS["carol"][0]).upload_grid(grid),
                 "an upload with the read role", "UploadGrid")
    expect_error("AuthenticationError",
                 lambda: d.client("no-such-token").upload_grid(grid),
                 "an upload with an unknown token")
    check(stored_files(SCRATCH / "daemon") == before,
          "a refused caller's upload left a file")

    # ------------------------------------------------ owners
    expect_error("PermissionDeniedError", lambda: bob.grid(sha),
                 "bob reading alice's grid", "admin role")
    expect_error("PermissionDeniedError", lambda: bob.delete_grid(sha),
                 "bob deleting alice's grid", "admin role")
    bob_spec = loaded_case({"uploaded_grid": sha})
    expect_error("PermissionDeniedError", lambda: bob.submit(bob_spec),
                 "bob running alice's grid", "spec.grid.uploaded_grid")
    expect_error("NotFoundError",
                 lambda: alice.submit(loaded_case({"uploaded_grid": "e" * 64})),
                 "a grid never uploaded", "dynderiv submit --grid")
    expect_error("InvalidArgumentError",
                 lambda: alice.submit(loaded_case({"uploaded_grid": "XYZ"})),
                 "a malformed hash", "64 lower-case hex digits")
    check(bob.grids() == [], f"bob sees {bob.grids()}")
    seen = root.grid(sha)
    check(seen.owners == ("alice",), f"root sees owners {seen.owners}")
    mine = bob.upload_grid(grid)
    check(mine.existing and mine.owners == ("bob",),
          f"bob's upload of the same bytes: {mine}")
    check(set(root.grid(sha).owners) == {"alice", "bob"},
          f"owners: {root.grid(sha).owners}")
    check(stored_files(SCRATCH / "daemon").count(f"{sha}.cgns") == 1,
          "the same bytes stored twice")
    check(alice.delete_grid(sha) is False, "alice's delete took bob's grid")
    check(f"{sha}.cgns" in stored_files(SCRATCH / "daemon"),
          "the file went while bob owns it")
    expect_error("PermissionDeniedError", lambda: alice.grid(sha),
                 "alice reading a grid she gave up", "admin role")

    # ------------------------------------------------ in use, restart
    # bob's case waits behind a blocker on the one worker.
    blocker = alice.submit(tiny_case(name="blocker",
                                     motion__pitch__amplitude_deg=0.7,
                                     identification__max_cycles=40))
    queued = bob.submit(bob_spec, force=True)
    wait_for(lambda: alice.get(blocker.id).state == "RUNNING", 30,
             "the blocker to run")
    expect_error("FailedPreconditionError", lambda: bob.delete_grid(sha),
                 "deleting a grid a queued case uses", queued.id)
    check(root.grid(sha).owners == ("bob",), "a refused delete changed owners")

d = Daemon(DYNDERIVD, SCRATCH / "daemon", tokens=TOKENS,
           limits={"max_grid_bytes": 3 * len(data)}).start()
try:
    check(any("queued cases recovered" in line for line in d.log),
          "the restart recovered no queued case:\n" + "".join(d.log))
    root = d.client(TOKENS["root"][0])
    root.cancel(blocker.id)
    done = root.wait(queued.id, timeout=240)
    check(done.state == "SUCCEEDED",
          f"{queued.id} after a restart: {done.state} {done.error}")
    after = {(r.name, r.method): r.value for r in root.derivatives(queued.id)}
    for key, value in local_derivatives.items():
        check(abs(after[key] - value) <= 1e-12 * max(1.0, abs(value)),
              f"{key} after the restart: {after[key]!r}, local {value!r}")
    bob = d.client(TOKENS["bob"][0])
    check(bob.delete_grid(sha) is True, "bob's delete left the file")
    check(f"{sha}.cgns" not in stored_files(SCRATCH / "daemon"),
          "the file outlived its last owner")
    expect_error("NotFoundError", lambda: root.grid(sha), "a deleted grid")
    # Finished cases keep their results.
    check(root.derivatives(case_id), "the first case lost its derivatives")
finally:
    d.terminate()
print("PASS")
