#!/usr/bin/env python3
"""dynderiv-client installs as a package and its README quick start runs.

In fresh virtual environments (Debian's python3, --system-site-packages,
no package index):
  * `pip install ./client/python`: the installed package, not the source
    tree, is imported; its version is the daemon's (CMake's
    PROJECT_VERSION and the solver_version a derivative records);
  * the README's Python quick-start block runs against a real daemon;
  * errors are typed: a spec with three bad fields raises
    InvalidArgumentError carrying all three, a wrong token
    AuthenticationError, a read token submitting PermissionDeniedError;
  * the sdist the backend writes installs on its own (protos inside), and
    `pip install -e` imports the source tree.

    package_test.py DYNDERIVD PROJECT_VERSION SCRATCH
"""
import json
import pathlib
import re
import shutil
import sys

from venv_harness import (ROOT, Daemon, Venv, check, clean_env, fail, run)

DAEMON, VERSION, SCRATCH = (sys.argv[1], sys.argv[2],
                            pathlib.Path(sys.argv[3]) / "python_package")
ADMIN = "package-admin-token-0123"
READER = "package-read-token-01234"

WHERE = """
import dynderiv_client, dynderiv.v1.service_pb2 as s
print(dynderiv_client.__version__)
print(dynderiv_client.__file__)
print(s.__file__)
"""

TYPED_ERRORS = """
import json, sys
import dynderiv_client as dc
spec = json.load(open("client/python/examples/diamond_pitch.json"))
spec["flow"]["mach"] = -2
spec["numerics"]["cfl"] = -1
spec["motion"]["pitch"]["amplitude_deg"] = 50
try:
    dc.Client(token=sys.argv[1]).submit(spec)
    sys.exit("a spec with three bad fields was accepted")
except dc.InvalidArgumentError as e:
    fields = sorted(v.field for v in e.field_violations)
    assert fields == ["spec.flow.mach", "spec.motion.pitch.amplitude_deg",
                      "spec.numerics.cfl"], fields
    assert all(f in str(e) for f in fields), str(e)
    assert isinstance(e, dc.DynderivError) and e.code == "INVALID_ARGUMENT"
try:
    list(dc.Client(token="not-a-token-the-daemon-knows").list())
    sys.exit("a wrong token was accepted")
except dc.AuthenticationError as e:
    assert e.code == "UNAUTHENTICATED", e.code
try:
    dc.Client(token=sys.argv[2]).submit("client/python/examples/diamond_pitch.json")
    sys.exit("a read token submitted")
except dc.PermissionDeniedError as e:
    assert e.code == "PERMISSION_DENIED", e.code
try:
    dc.Client(token=sys.argv[1]).submit("no/such/case.json")
    sys.exit("a missing case file was accepted")
except dc.InvalidArgumentError as e:
    assert "no/such/case.json" in str(e), str(e)
rows = dc.Client(token=sys.argv[1]).query(geometry_family="SECTION")
versions = {r.derivative.provenance.solver_version for r in rows
            if r.derivative.provenance}
assert versions == {dc.__version__}, (versions, dc.__version__)
print("typed errors and versions: OK")
"""


def readme_quickstart():
    text = (ROOT / "README.md").read_text()
    m = re.search(r"<!-- quickstart: python[^>]*-->\s*```python\n(.*?)```",
                  text, re.S)
    if not m:
        fail("README.md has no <!-- quickstart: python --> block")
    return m.group(1)


def where(venv):
    r = venv.python_code(WHERE, "import the package")
    return r.stdout.split()


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    SCRATCH.mkdir(parents=True)

    # pip install ./client/python, as the README says.
    venv = Venv(SCRATCH / "venv")
    venv.install("./client/python")
    version, package, stubs = where(venv)
    check(version == VERSION, f"package version {version}, daemon {VERSION}")
    for f in (package, stubs):
        check(f.startswith(str(venv.path)), f"{f} is not the installed copy")

    tokens = {"admin": (ADMIN, "admin"), "reader": (READER, "read")}
    with Daemon(DAEMON, SCRATCH / "daemon", tokens=tokens) as d:
        env = clean_env(DYNDERIV_SERVER=d.address, DYNDERIV_TOKEN=ADMIN)
        r = venv.python_code(readme_quickstart(), "the README quick start",
                             env=env)
        check(re.search(r"SUCCEEDED: Cm_q \+ Cm_alphadot = -0\.1\d+", r.stdout),
              f"quick start printed:\n{r.stdout}")
        check("integral" in r.stdout and "linear_supersonic" in r.stdout,
              f"the quick start's table lacks the CFD or theory rows:\n"
              f"{r.stdout}")
        check("100" in r.stderr, f"no progress bar on stderr:\n{r.stderr}")
        print(r.stdout.strip())
        r = run([venv.python, "-c", TYPED_ERRORS, ADMIN, READER],
                "typed errors", env=env)
        print(r.stdout.strip())

    # The sdist carries everything it needs (protos, backend, PKG-INFO).
    dist = SCRATCH / "dist"
    dist.mkdir()
    r = venv.python_code(
        "import sys; sys.path.insert(0, 'client/python/_build_backend'); "
        f"import dynderiv_build as b; print(b.build_sdist({str(dist)!r}))",
        "build the sdist")
    sdist = dist / r.stdout.strip()
    from_sdist = Venv(SCRATCH / "venv-sdist")
    from_sdist.install(str(sdist))
    version, package, _ = where(from_sdist)
    check(version == VERSION and package.startswith(str(from_sdist.path)),
          f"from the sdist: version {version}, {package}")

    editable = Venv(SCRATCH / "venv-editable")
    editable.install("-e", "./client/python")
    version, package, stubs = where(editable)
    check(version == VERSION, f"editable install: version {version}")
    check(package == str(ROOT / "client/python/dynderiv_client/__init__.py"),
          f"editable install imports {package}")
    check(stubs.startswith(str(editable.path)), f"editable stubs: {stubs}")
    print("python package: OK")


if __name__ == "__main__":
    main()
