"""What the Python tests of tests/install share: the paths CMake hands them, running a dynalist
executable, scratch directories. Run by Debian's /usr/bin/python3 (ctest, tests/install/
CMakeLists.txt), standard library only except python3-jsonschema in schema_test.py."""

import os
import subprocess
import tempfile
from pathlib import Path

BINARY = Path(os.environ["DYNALIST_BINARY"])  # the build's dynalist
SOURCE = Path(os.environ["DYNALIST_SOURCE_DIR"])
BUILD = Path(os.environ["DYNALIST_BUILD_DIR"])
VERSION = os.environ["DYNALIST_VERSION"]  # project(VERSION) of CMakeLists.txt
SANITIZED = os.environ.get("DYNALIST_SANITIZED") == "1"  # an ASan + UBSan build
MAN_PAGE = BUILD / "dynalist.1"
COMPLETION = BUILD / "dynalist.bash-completion"


def run(args, binary=BINARY, cwd=None, env=None):
    """binary ARGS, its standard output and error as text."""
    return subprocess.run([str(binary), *map(str, args)], cwd=cwd, env=env, capture_output=True,
                          text=True, check=False)


def tool(args, cwd=None):
    """A build tool (cmake, cpack, dpkg-deb, ...) that must succeed; its standard output."""
    done = subprocess.run(list(map(str, args)), cwd=cwd, capture_output=True, text=True,
                          check=False)
    if done.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, args))} exited {done.returncode}:\n"
                             f"{done.stdout}{done.stderr}")
    return done.stdout


def scratch(name):
    """A fresh directory, removed at exit; a TemporaryDirectory whose .path is a Path."""
    d = tempfile.TemporaryDirectory(prefix=f"dynalist-{name}-")
    d.path = Path(d.name)
    return d


def listing(binary, deck, tapes, cwd):
    """The reproducible listing of DECK by BINARY run in CWD (exit status 0 asserted by caller)."""
    return run(["run", "--reproducible", deck, "--tape-dir", tapes], binary=binary, cwd=cwd)

