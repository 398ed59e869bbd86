"""Shared by the Python tests: the foilx command (argv[1]), a runner of it,
and a tiny check() that collects failures with their inputs."""
import json
import os
import subprocess
import sys

FOILX = sys.argv[1] if len(sys.argv) > 1 else "foilx"
SOURCE = sys.argv[2] if len(sys.argv) > 2 else "."
_failures = []


def cli(*args, check=True):
    """foilx ARGS: (exit status, stdout, stderr)."""
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0")
    env.pop("LD_PRELOAD", None)
    p = subprocess.run([FOILX, *args], capture_output=True, text=True, env=env)
    if check and p.returncode not in (0, 1):
        raise RuntimeError(f"foilx {' '.join(args)}: exit {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


def check(ok, what):
    if not ok:
        _failures.append(what)
        print("FAIL:", what)


def done(name):
    if _failures:
        print(f"{name}: {len(_failures)} failure(s)")
        sys.exit(1)
    print(f"{name}: PASS")
