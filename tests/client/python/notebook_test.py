#!/usr/bin/env python3
"""The example notebook runs headless against a real daemon and writes
its figures.

client/python/examples/quickstart.ipynb is executed by nbclient (Debian's
python3-nbclient, python3-ipykernel) in a kernel of a fresh virtual
environment holding `pip install './client/python[notebook]'`. Every cell
must run (the notebook asserts the sweep is damped and near theory), and
the hysteresis and pivot-sweep figures must be PNG images with content.

    notebook_test.py DYNDERIVD SCRATCH
"""
import pathlib
import shutil
import sys

from venv_harness import (ROOT, Daemon, Venv, check, clean_env, run)

DAEMON, SCRATCH = sys.argv[1], pathlib.Path(sys.argv[2]) / "python_notebook"
KERNEL = "dynderiv-notebook-test"

EXECUTE = """
import sys
import nbclient, nbformat
notebook, out, workdir, kernel = sys.argv[1:5]
nb = nbformat.read(notebook, as_version=4)
nbclient.NotebookClient(nb, kernel_name=kernel, timeout=600,
                        resources={"metadata": {"path": workdir}}).execute()
nbformat.write(nb, out)
errors = [o for c in nb.cells if c.cell_type == "code"
          for o in c.get("outputs", []) if o.get("output_type") == "error"]
assert not errors, errors
print("cells run:", sum(c.cell_type == "code" for c in nb.cells))
"""


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    SCRATCH.mkdir(parents=True)
    venv = Venv(SCRATCH / "venv")
    venv.install("./client/python[notebook]")
    # A kernel of this environment (Debian's own kernel spec would start
    # /usr/bin/python3, which does not see the installed package).
    run([venv.python, "-m", "ipykernel", "install", "--sys-prefix",
         "--name", KERNEL], "install the kernel spec")
    workdir = SCRATCH / "work"
    shutil.copytree(ROOT / "client/python/examples", workdir)
    figures = SCRATCH / "figures"
    with Daemon(DAEMON, SCRATCH / "daemon", workers=2) as d:
        env = clean_env(DYNDERIV_SERVER=d.address, DYNDERIV_FIGURES=str(figures),
                        MPLBACKEND="Agg")
        r = run([venv.python, "-c", EXECUTE,
                 str(workdir / "quickstart.ipynb"),
                 str(SCRATCH / "quickstart.executed.ipynb"), str(workdir),
                 KERNEL], "execute the notebook", env=env, timeout=900)
        print(r.stdout.strip())
    for name in ("hysteresis.png", "pivot_sweep.png"):
        f = figures / name
        check(f.exists(), f"the notebook wrote no {name}")
        data = f.read_bytes()
        check(data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000,
              f"{name}: {len(data)} bytes, not a PNG with a plot")
    print("notebook: OK")


if __name__ == "__main__":
    main()
