"""A fresh virtual environment with dynderiv-client installed, as a user
on Debian 12 makes one: Debian's python3 with --system-site-packages (it
sees python3-grpcio, python3-protobuf, python3-pandas, ...), `pip install`
of the source directory, and no package index (PIP_NO_INDEX: a step that
needs one fails here instead of hanging on a network that is not there).
"""
import os
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "tests" / "e2e"))

from daemon_harness import Daemon, check, fail, tiny_case  # noqa: E402,F401

DEBIAN_PYTHON = "/usr/bin/python3"


def clean_env(**extra):
    """The environment of a user's shell: no source-tree stubs or paths."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "DYNDERIV_PYTHON_STUBS",
                        "VIRTUAL_ENV", "PYTHONHOME")}
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
               PYTHONDONTWRITEBYTECODE="1", **extra)
    return env


def run(command, what, cwd=ROOT, env=None, timeout=300):
    r = subprocess.run(command, cwd=cwd, env=env or clean_env(),
                       capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        fail(f"{what}: `{' '.join(map(str, command))}` exited "
             f"{r.returncode}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r


class Venv:
    def __init__(self, path):
        self.path = pathlib.Path(path)
        shutil.rmtree(self.path, ignore_errors=True)
        run([DEBIAN_PYTHON, "-m", "venv", "--system-site-packages",
             str(self.path)], "create the virtual environment")
        self.python = self.path / "bin" / "python"
        self.pip = self.path / "bin" / "pip"

    def install(self, *args):
        return run([self.pip, "install", *args], f"pip install {args}")

    def python_code(self, code, what, cwd=ROOT, env=None, timeout=300):
        return run([self.python, "-c", code], what, cwd=cwd, env=env,
                   timeout=timeout)
