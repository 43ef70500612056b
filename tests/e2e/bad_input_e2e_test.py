#!/usr/bin/env python3
"""Bad input and security (issue: the service).

Each bad request gets the right status code and a message naming the
problem, and the daemon stays up and keeps serving: malformed JSON,
unknown fields, out-of-range values (with the field in the
google.rpc.BadRequest details), huge requests, cases past the limits,
unknown ids, cancelling a finished case, missing or wrong tokens, a read
token submitting, cancelling another's case; bad daemon configs; TLS.

    bad_input_e2e_test.py DYNDERIVD DYNDERIV SCRATCH
"""
import json
import shutil
import subprocess
import sys

import grpc

from daemon_harness import (Daemon, DynderivError, check, fail, tiny_case)
import dynderiv_client as dc  # noqa: E402 (on the path the harness set)

DAEMON, CLI, SCRATCH = sys.argv[1], sys.argv[2], sys.argv[3] + "/bad_input_e2e"
TOKENS = {"root": ("admin-token-0123456789", "admin"),
          "alice": ("alice-token-0123456789", "submit"),
          "bob": ("bob-token-0123456789abc", "submit"),
          "carol": ("carol-token-0123456789", "read")}


# The client's error class for each status code the daemon answers with.
ERROR_CLASS = {"UNAUTHENTICATED": dc.AuthenticationError,
               "PERMISSION_DENIED": dc.PermissionDeniedError,
               "INVALID_ARGUMENT": dc.InvalidArgumentError,
               "NOT_FOUND": dc.NotFoundError,
               "FAILED_PRECONDITION": dc.FailedPreconditionError,
               "RESOURCE_EXHAUSTED": dc.ResourceExhaustedError,
               "UNAVAILABLE": dc.UnavailableError}


def expect(code, words, call, *args, field=None, **kwargs):
    try:
        call(*args, **kwargs)
    except DynderivError as e:
        check(e.code == code, f"expected {code}, got {e.code}: {e.message}")
        check(type(e) is ERROR_CLASS[code],
              f"{code} raised {type(e).__name__}")
        for w in words:
            check(w in e.message, f"{code} message lacks {w!r}: {e.message}")
        if field is not None:
            fields = [f for f, _ in e.field_violations]
            check(field in fields, f"field violations {fields}, expected "
                  f"{field!r}")
        return e
    fail(f"expected {code} from {getattr(call, '__name__', call)}{args}")


def cli(address, token, *args, expect_code):
    r = subprocess.run([CLI, *args, "--server", address, "--token", token],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == expect_code, f"dynderiv {args} exited "
          f"{r.returncode}, expected {expect_code}: {r.stderr}")
    return r


def bad_configs(scratch):
    cases = [
        ({"listen": "0.0.0.0:0"}, "--allow-remote"),
        ({"listen": "0.0.0.0:0", "allow_remote": True}, "tokens"),
        ({"wokers": 2}, "wokers"),
        ({"workers": 0}, "workers = 0"),
        ({"tokens": [{"name": "x", "token": "short", "role": "read"}]},
         "at least 16"),
        ({"tokens": [{"name": "x", "token": "0123456789abcdef0", "role":
                      "root"}]}, "role"),
        ({"tls": {"cert": "/nonexistent.pem"}}, "both cert and key"),
    ]
    for i, (config, words) in enumerate(cases):
        path = scratch / f"bad_config_{i}.json"
        base = {"db": str(scratch / "unused.db"), "http": ""}
        base.update(config)
        path.write_text(json.dumps(base))
        r = subprocess.run([DAEMON, "--config", str(path)],
                           capture_output=True, text=True, timeout=20)
        check(r.returncode == 2 and words in r.stderr,
              f"config {config}: exit {r.returncode}, stderr {r.stderr!r}")
    r = subprocess.run([DAEMON, "--listen", "10.1.2.3:50051", "--db",
                        str(scratch / "unused.db")], capture_output=True,
                       text=True, timeout=20)
    check(r.returncode == 2 and "--allow-remote" in r.stderr,
          f"--listen beyond loopback: {r.stderr}")


def tls(scratch):
    key, cert = scratch / "key.pem", scratch / "cert.pem"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes",
                    "-keyout", str(key), "-out", str(cert), "-days", "2",
                    "-subj", "/CN=localhost", "-addext",
                    "subjectAltName=DNS:localhost,IP:127.0.0.1"],
                   check=True, capture_output=True)
    with Daemon(DAEMON, scratch / "tls", extra={
            "tls": {"cert": str(cert), "key": str(key)}}) as d:
        from dynderiv_client import Client
        c = Client(d.address, tls_ca=str(cert))
        check(c.health() == "SERVING", "TLS health")
        check(list(c.list()) == [], "TLS list")
        plain = Client(d.address, timeout=5)
        expect("UNAVAILABLE", [], plain.get, "c-000001")
        r = subprocess.run([CLI, "health", "--server", d.address, "--tls-ca",
                            str(cert)], capture_output=True, text=True)
        check(r.returncode == 0 and "SERVING" in r.stdout, f"CLI TLS {r}")
        check(d.terminate() == 0, "TLS daemon SIGTERM")


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    d = Daemon(DAEMON, SCRATCH, tokens=TOKENS,
               limits={"max_cells": 20000, "max_steps": 1000,
                       "max_request_bytes": 1 << 20}).start()
    anonymous = d.client()
    wrong = d.client("not-a-known-token-xyz")
    root = d.client(TOKENS["root"][0])
    alice = d.client(TOKENS["alice"][0])
    bob = d.client(TOKENS["bob"][0])
    carol = d.client(TOKENS["carol"][0])

    # Tokens and roles. Health needs none.
    check(anonymous.health() == "SERVING", "health without a token")
    expect("UNAUTHENTICATED", ["bearer token"], anonymous.get, "c-000001")
    expect("UNAUTHENTICATED", ["not known"], wrong.get, "c-000001")
    expect("PERMISSION_DENIED", ["carol", "read", "SubmitCase", "submit"],
           carol.submit, tiny_case())
    case = alice.submit(tiny_case(name="alice case"))
    check(case.owner == "alice", f"owner {case.owner}")
    expect("PERMISSION_DENIED", ["alice", "admin"], bob.cancel, case.id)
    check(carol.get(case.id).id == case.id, "a reader cannot read")
    final = alice.wait(case.id, timeout=120)
    check(final.state == "SUCCEEDED", f"case {final.state}")
    expect("FAILED_PRECONDITION", ["already finished", "SUCCEEDED"],
           alice.cancel, case.id)
    queued = bob.submit(tiny_case(name="bob case", flow={"mach": 2.2}))
    root.cancel(queued.id)  # admin may cancel anyone's
    check(root.wait(queued.id, timeout=60).state == "CANCELLED",
          "admin cancel")
    log = "".join(d.log)
    for name, (token, _) in TOKENS.items():
        check(token not in log, f"the log shows {name}'s token")

    # Spec errors name the field, in the message and in the details.
    expect("INVALID_ARGUMENT", ["amplitude_deg", "25"], alice.submit,
           tiny_case(motion={"pitch": {"amplitude_deg": 25,
                                       "reduced_frequency": 0.2}}),
           field="spec.motion.pitch.amplitude_deg")
    # Three bad fields: all three, as data, in one refusal (Python client).
    three = tiny_case(flow={"mach": -2},
                      motion={"pitch": {"amplitude_deg": 50,
                                        "reduced_frequency": 0.2}},
                      numerics__cfl=-1)
    e = expect("INVALID_ARGUMENT", ["3 fields are invalid"], alice.submit,
               three)
    fields = sorted(f for f, _ in e.field_violations)
    check(fields == ["spec.flow.mach", "spec.motion.pitch.amplitude_deg",
                     "spec.numerics.cfl"], f"three violations: {fields}")
    check(any("(0, 20]" in text for _, text in e.field_violations),
          f"descriptions say what is allowed: {e.field_violations}")
    # … and by the CLI, with the connection flags before the subcommand.
    three_file = d.scratch / "three_bad_fields.json"
    three_file.write_text(json.dumps(three))
    r = subprocess.run([CLI, "--server", d.address, "--token",
                        TOKENS["alice"][0], "submit", str(three_file)],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 2, f"CLI exit {r.returncode}: {r.stderr}")
    for path in ("spec.flow.mach = -2", "spec.motion.pitch.amplitude_deg = 50",
                 "spec.numerics.cfl = -1"):
        check(f"\n  {path}" in r.stderr, f"CLI names {path}: {r.stderr}")
    expect("INVALID_ARGUMENT", ["reduced_frequency"], alice.submit,
           tiny_case(motion={"pitch": {"amplitude_deg": 1,
                                       "reduced_frequency": -0.1}}))
    expect("INVALID_ARGUMENT", ["flow.mach"], alice.submit,
           tiny_case(flow={"mach": 0}))
    expect("INVALID_ARGUMENT", ["grid.plot3d_file", "reads no file"],
           alice.submit, tiny_case(grid={"plot3d_file": "/etc/passwd"}),
           field="spec.grid.plot3d_file", upload_grid_files=False)
    expect("INVALID_ARGUMENT", ["name", "contains"], alice.submit,
           tiny_case(name="bad\nname"), field="spec.name")
    expect("INVALID_ARGUMENT", ["priority = 500"], alice.submit, tiny_case(),
           priority=500, field="priority")
    expect("RESOURCE_EXHAUSTED", ["cells", "20000"], alice.submit,
           tiny_case(grid={"axial": 400, "normal": 100}))
    expect("RESOURCE_EXHAUSTED", ["physical steps", "1000"], alice.submit,
           tiny_case(identification={"min_cycles": 2, "max_cycles": 50}))
    # Malformed JSON and unknown fields are refused before any call.
    expect("INVALID_ARGUMENT", [], alice.submit, '{"name": "x", ')
    expect("INVALID_ARGUMENT", ["nmae"], alice.submit, '{"nmae": "x"}')
    bad_file = d.scratch / "unknown_field.json"
    bad_file.write_text('{"name": "x", "flow": {"mach": 2, "machh": 3}}')
    r = cli(d.address, TOKENS["alice"][0], "submit", str(bad_file),
            expect_code=2)
    check("machh" in r.stderr, f"CLI unknown field: {r.stderr}")
    bad_file.write_text('{"name": ')
    cli(d.address, TOKENS["alice"][0], "submit", str(bad_file), expect_code=2)
    cli(d.address, "not-a-known-token-xyz", "list", expect_code=5)
    cli(d.address, TOKENS["carol"][0], "cancel", case.id, expect_code=5)
    # A garbage request body and a huge request.
    raw = grpc.insecure_channel(d.address).unary_unary(
        "/dynderiv.v1.DerivativeService/SubmitCase")
    try:
        raw(b"\xff\xff\xff\xff garbage", timeout=10,
            metadata=[("authorization", "Bearer " + TOKENS["alice"][0])])
        fail("a garbage request was accepted")
    except grpc.RpcError as e:
        # gRPC itself refuses a body that does not parse (1.51's callback
        # server answers UNIMPLEMENTED); the handler never sees it.
        check(e.code() in (grpc.StatusCode.INTERNAL,
                           grpc.StatusCode.INVALID_ARGUMENT,
                           grpc.StatusCode.UNIMPLEMENTED),
              f"garbage request: {e.code()} {e.details()}")
    check(anonymous.health() == "SERVING", "health after a garbage request")
    expect("RESOURCE_EXHAUSTED", [], alice.submit,
           tiny_case(name="x" * (2 << 20)))

    # Unknown ids, channels and filters.
    expect("NOT_FOUND", ["c-424242"], carol.get, "c-424242")
    expect("INVALID_ARGUMENT", ["id", "not a case id"], carol.get, "xyz",
           field="id")
    expect("NOT_FOUND", ["c-424242"], lambda: list(carol.watch("c-424242")))
    expect("NOT_FOUND", [], carol.history, "c-424242")
    expect("INVALID_ARGUMENT", ["nope", "known"], carol.history, case.id,
           channels=["nope"])
    expect("NOT_FOUND", [], carol.derivatives, "c-424242")
    expect("INVALID_ARGUMENT", ["mach.min", "mach.max"], carol.query,
           mach=(3, 2))
    expect("INVALID_ARGUMENT", ["page_size = 20000"], carol.query,
           page_size=20000)
    expect("INVALID_ARGUMENT", ["flow_models", "K_OMEGA", "RANS_SA"],
           carol.query, flow_models=["K_OMEGA"])
    expect("INVALID_ARGUMENT", ["flow_models[0]", "EULER"], carol.query,
           flow_models=["MODEL_UNSPECIFIED"])
    expect("INVALID_ARGUMENT", ["sa_compressibility_correction", "'yes'"],
           carol.query, sa_compressibility_correction="yes")
    expect("INVALID_ARGUMENT", ["page_size = 5000"],
           lambda: list(carol.list(page_size=5000)))

    # Still up and serving; the stored case is intact.
    check(anonymous.health() == "SERVING", "health after the bad input")
    check(len(carol.derivatives(case.id)) > 0, "stored data lost")
    check(d.terminate() == 0, "SIGTERM")

    bad_configs(d.scratch)
    tls(d.scratch)
    print("bad input e2e: OK")


if __name__ == "__main__":
    main()
