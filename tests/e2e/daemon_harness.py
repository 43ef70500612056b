"""Starts and stops a real dynderivd for the end-to-end tests.

    with Daemon(DYNDERIVD, scratch, tokens=...) as d:
        client = d.client(token)

The daemon listens on 127.0.0.1 with a port it picks (its log line
"serving dynderiv.v1 on ADDR" gives it); its store and checkpoints live in
`scratch`, so a second Daemon on the same directory is a restart.
"""
import atexit
import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import threading
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "client" / "python"))

from dynderiv_client import Client, DynderivError  # noqa: E402,F401

# A forced pitch of a 3 % diamond section at Mach 2 on 960 cells: a few
# seconds on one thread, checkpoints every 8 steps, 4 whole cycles.
TINY_CASE = {
    "name": "e2e diamond pitch",
    "geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.03,
                             "chord": 1}},
    "grid": {"axial": 48, "normal": 20, "wall_spacing": 0.01,
             "growth_limit": 1.3, "outer_distance": 4},
    "flow": {"mach": 2},
    "reference": {"moment_center": {"x": 0.35}},
    "motion": {"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.2}},
    "numerics": {"steps_per_cycle": 32, "cfl": 10, "max_inner_iterations": 25,
                 "steady_residual_drop": 3, "checkpoint_interval": 8,
                 "threads": 1},
    # A tolerance no run meets: every run goes the full max_cycles.
    "identification": {"min_cycles": 2, "max_cycles": 4,
                       "convergence_tolerance": 1e-9},
}


def tiny_case(**changes):
    spec = json.loads(json.dumps(TINY_CASE))
    for path, value in changes.items():
        node = spec
        keys = path.split("__")
        for k in keys[:-1]:
            node = node.setdefault(k, {})
        node[keys[-1]] = value
    return spec


def fail(message):
    print("FAIL:", message, flush=True)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


class Daemon:
    def __init__(self, binary, scratch, tokens=None, workers=1, extra=None,
                 max_queue=None, limits=None):
        self.binary = binary
        self.scratch = pathlib.Path(scratch)
        self.scratch.mkdir(parents=True, exist_ok=True)
        config = {"listen": "127.0.0.1:0", "http": "",
                  "db": str(self.scratch / "dynderiv.db"),
                  "data_dir": str(self.scratch / "data"),
                  "workers": workers, "threads_per_case": 1}
        if tokens:
            config["tokens"] = [{"name": n, "token": t, "role": r}
                                for n, (t, r) in tokens.items()]
        config["limits"] = dict(limits or {})
        if max_queue:
            config["limits"]["max_queue"] = max_queue
        config.update(extra or {})
        self.config_path = self.scratch / "dynderivd.json"
        self.config_path.write_text(json.dumps(config, indent=2))
        self.process = None
        self.address = None
        self.log = []

    def start(self, timeout=20):
        self.log = []
        self.process = subprocess.Popen(
            [self.binary, "--config", str(self.config_path)],
            stderr=subprocess.PIPE, text=True)
        ready = threading.Event()

        def pump():
            for line in self.process.stderr:
                self.log.append(line)
                m = re.search(r"serving dynderiv\.v1 on (\S+)", line)
                if m:
                    self.address = m.group(1)
                    ready.set()
        threading.Thread(target=pump, daemon=True).start()
        # A failed check exits the test at once; the daemon must not
        # outlive it (ctest would wait on its pipes until the timeout).
        atexit.register(self._kill_if_alive)
        if not ready.wait(timeout):
            self.process.kill()
            fail("dynderivd did not start:\n" + "".join(self.log))
        return self

    def client(self, token=None, timeout=60.0):
        return Client(self.address, token=token, timeout=timeout)

    def kill(self):
        self.process.send_signal(signal.SIGKILL)
        self.process.wait()

    def terminate(self, timeout=60):
        self.process.send_signal(signal.SIGTERM)
        return self.process.wait(timeout)

    def _kill_if_alive(self):
        if self.alive():
            self.process.kill()
            self.process.wait()

    def alive(self):
        return self.process is not None and self.process.poll() is None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        if self.alive():
            self.terminate()


def wait_for(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    fail(f"timed out after {timeout} s waiting for {what}")


def derivative_map(response):
    return {(d.name, d.method): d.value for d in response}


def check_contiguous(history, what):
    steps = list(history.steps)
    check(steps == list(range(len(steps))),
          f"{what}: steps are not 0..{len(steps) - 1} without gaps or "
          f"duplicates: {steps[:5]}...")
