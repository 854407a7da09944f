"""What the Python tests share: where the sources and the program are
(set by ctest, tests/python/CMakeLists.txt), the program run as the user
runs it, and its CSV read back exactly (17 significant digits read by
float() give the very double)."""

import os
import subprocess

import numpy as np
import pytest

SOURCE_DIR = os.environ.get("BLOCKFLOW_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("BLOCKFLOW_EXE", "blockflow")


def source(*parts):
    return os.path.join(SOURCE_DIR, *parts)


def run_cli(*args, check=True):
    """Runs `blockflow ARGS` from the source directory; returns (code, stdout, stderr)."""
    p = subprocess.run([EXE, *args], cwd=SOURCE_DIR, capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError("blockflow %s exited %d:\n%s" % (" ".join(args), p.returncode, p.stderr))
    return p.returncode, p.stdout, p.stderr


def read_csv(path):
    """(columns after t, t array, values array (rows x columns)) of a CSV the
    program wrote; comment lines ('# labels:', '# stopped:') skipped."""
    with open(path, encoding="utf-8") as f:
        lines = [line.rstrip("\n") for line in f if not line.startswith("#")]
    header = lines[0].split(",")
    assert header[0] == "t"
    rows = [[float(x) for x in line.split(",")] for line in lines[1:] if line]
    data = np.array(rows, dtype=float).reshape(len(rows), len(header))
    return header[1:], data[:, 0], data[:, 1:]


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture(autouse=True)
def _in_source_dir(monkeypatch):
    # Relative paths in the tests are the repository's.
    monkeypatch.chdir(SOURCE_DIR)
