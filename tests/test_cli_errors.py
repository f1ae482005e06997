"""The command line: a user error is one line on stderr and exit status 2."""
import subprocess
import sys


def _run(*args):
    return subprocess.run([sys.executable, "-m", "swathlib", *args], capture_output=True, text=True, timeout=120)


def test_unknown_command_exits_2():
    r = _run("frobnicate")
    assert r.returncode == 2 and "Traceback" not in r.stderr


def test_no_command_exits_2():
    r = _run()
    assert r.returncode == 2 and "Traceback" not in r.stderr
