#!/usr/bin/env python3
"""Shell completion of the dynderiv CLI, and the examples in its --help.

`dynderiv completion bash|zsh` is generated from the CLI's own definitions;
this drives each script in its shell as a user's TAB would:
  * bash: _dynderiv with COMP_WORDS/COMP_CWORD set, as readline calls it;
  * zsh: an interactive `zsh -f` on a pseudo-terminal with compinit, the
    script sourced, compadd wrapped to record what it was offered, and a
    real TAB typed.
Then every subcommand's --help must carry examples, and each example may
only use options that subcommand has.

    completion_test.py DYNDERIV SCRATCH
"""
import os
import pathlib
import pty
import re
import select
import shutil
import subprocess
import sys
import time

CLI, SCRATCH = sys.argv[1], pathlib.Path(sys.argv[2]) / "completion"
ROOT = pathlib.Path(__file__).resolve().parents[2]
SUBCOMMANDS = ["identify", "grid", "run", "estimate", "defaults", "submit",
               "list", "show", "watch", "cancel", "results", "history",
               "query", "health", "completion"]
STATES = ["QUEUED", "RUNNING", "SUCCEEDED", "FAILED", "CANCELLED"]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message, flush=True)


def script(shell):
    r = subprocess.run([CLI, "completion", shell], capture_output=True,
                       text=True, timeout=30)
    check(r.returncode == 0, f"completion {shell} exited {r.returncode}")
    path = SCRATCH / f"dynderiv.{shell}"
    path.write_text(r.stdout)
    return path


def bash_complete(path, line):
    """What bash offers at the end of `line`."""
    words = line.split(" ")
    quoted = " ".join("'" + w + "'" for w in words)
    program = (f"source {path}\nCOMP_WORDS=({quoted})\n"
               f"COMP_CWORD={len(words) - 1}\n_dynderiv\n"
               "printf '%s\\n' \"${COMPREPLY[@]}\"\n")
    r = subprocess.run(["bash", "--norc", "--noprofile", "-c", program],
                       capture_output=True, text=True, cwd=ROOT, timeout=30)
    check(r.returncode == 0 and not r.stderr,
          f"bash completing {line!r}: {r.returncode} {r.stderr}")
    return [w for w in r.stdout.split("\n") if w]


def zsh_complete(path, line, timeout=10.0):
    """What zsh's completion system offers when TAB is typed after `line`."""
    hits = SCRATCH / "zsh_hits"
    hits.unlink(missing_ok=True)
    setup = (
        "autoload -Uz compinit && compinit -u -D\n"
        f"source {path}\n"
        # Record every match offered instead of showing it.
        "compadd() { local -a __hits; builtin compadd -A __hits \"$@\"; "
        f"(( $#__hits )) && print -rl -- $__hits >> {hits}; }}\n")
    master, slave = pty.openpty()
    env = {"PATH": os.environ["PATH"], "HOME": str(SCRATCH), "TERM": "dumb"}
    p = subprocess.Popen(["zsh", "-f", "-i"], stdin=slave, stdout=slave,
                         stderr=slave, cwd=ROOT, env=env,
                         start_new_session=True)
    os.close(slave)
    try:
        os.write(master, setup.encode())
        os.write(master, (line + "\t").encode())
        deadline, size, stable_since = time.monotonic() + timeout, -1, None
        while time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    os.read(master, 65536)  # drain the terminal
                except OSError:
                    break
            now = hits.stat().st_size if hits.exists() else -1
            if now != size:
                size, stable_since = now, time.monotonic()
            elif size > 0 and time.monotonic() - stable_since > 0.5:
                break
    finally:
        p.kill()
        p.wait()
        os.close(master)
    return hits.read_text().split("\n") if hits.exists() else []


def test_bash():
    path = script("bash")
    got = bash_complete(path, "dynderiv ")
    check(all(s in got for s in SUBCOMMANDS), f"bash subcommands: {got}")
    check(bash_complete(path, "dynderiv su") == ["submit"], "bash: su")
    check(bash_complete(path, "dynderiv list --state ") == STATES,
          f"bash --state: {bash_complete(path, 'dynderiv list --state ')}")
    check(bash_complete(path, "dynderiv list --state RU") == ["RUNNING"],
          "bash --state RU")
    fams = bash_complete(path, "dynderiv query --family ")
    check("OGIVE_CYLINDER" in fams and "SECTION" in fams
          and not any("UNSPECIFIED" in f for f in fams), f"families {fams}")
    check(bash_complete(path, "dynderiv results c-1 --normalization ")
          == ["L/V", "L/2V"], "bash --normalization")
    opts = bash_complete(path, "dynderiv run --")
    check({"--out", "--resume", "--threads", "--vtk-every"} <= set(opts)
          and "--tag" not in opts, f"bash run options {opts}")
    check(bash_complete(path, "dynderiv run cases/de") == ["cases/demo.json"],
          "bash: a case file")
    check(bash_complete(path, "dynderiv run cases/demo.json --out cas")
          == ["cases"], "bash: --out completes directories")
    check(bash_complete(path, "dynderiv submit --priority ") == [],
          "bash: a number is not guessed")
    check(bash_complete(path, "dynderiv --server h:1 --tok") == ["--token"],
          "bash: connection flags before the subcommand")
    check(bash_complete(path, "dynderiv completion ") == ["bash", "zsh"],
          "bash: completion's shells")


def test_zsh():
    path = script("zsh")
    r = subprocess.run(["zsh", "-n", str(path)], capture_output=True,
                       text=True)
    check(r.returncode == 0, f"zsh -n: {r.stderr}")
    got = zsh_complete(path, "dynderiv ")
    check(all(s in got for s in SUBCOMMANDS), f"zsh subcommands: {got}")
    got = zsh_complete(path, "dynderiv list --state ")
    check(all(s in got for s in STATES), f"zsh --state: {got}")
    got = zsh_complete(path, "dynderiv run --")
    check({"--out", "--resume", "--threads"} <= set(got), f"zsh run: {got}")
    got = zsh_complete(path, "dynderiv run cases/")
    check("demo.json" in got or "cases/demo.json" in got,
          f"zsh: a case file: {got}")


def test_help_examples():
    for sub in SUBCOMMANDS:
        r = subprocess.run([CLI, sub, "--help"], capture_output=True,
                           text=True, timeout=30)
        text = r.stdout
        check(r.returncode == 0 and "\nExamples:\n" in text,
              f"{sub} --help has no examples")
        options = set(re.findall(r"^\s+(?:-\w, ?)?(--[\w-]+)", text, re.M))
        examples = [l.strip() for l in text.split("\nExamples:\n")[-1]
                    .splitlines() if l.strip().startswith("dynderiv ")]
        check(examples, f"{sub}: no `dynderiv ...` example")
        for example in examples:
            check(example.split()[1] == sub, f"{sub}: example {example!r} "
                  "is another command's")
            for flag in re.findall(r"(?<!\S)(--[\w-]+)", example):
                check(flag in options, f"{sub}: example {example!r} uses "
                      f"{flag}, which `{sub}` does not have")


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    SCRATCH.mkdir(parents=True)
    test_bash()
    if shutil.which("zsh"):
        test_zsh()
    else:
        check(False, "zsh is not installed (deploy/install-deps.sh)")
    test_help_examples()
    if failures:
        sys.exit(f"{len(failures)} failures")
    print("completion: OK")


if __name__ == "__main__":
    main()
