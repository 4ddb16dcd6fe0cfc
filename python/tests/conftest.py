"""Shared fixtures of the Python tests: the source tree, the CLI binary the package is compared with, its runs.

The CLI is SUNSIM_BINARY when set, else <root>/build/sunsim (what ./test.sh builds before this step); it runs with
SUNSIM_DATA_DIR set to the package's tables, so that messages naming a table name the same file.
"""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def sigint_default():
    """Python's own Ctrl-C handler for the test: a process started with SIGINT ignored (a job put in the
    background by a non-interactive shell, nohup) inherits SIG_IGN, and Python then installs no handler, so the
    interrupt tests would test nothing but that. Restored afterwards."""
    import signal

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def cli() -> str:
    exe = os.environ.get("SUNSIM_BINARY") or str(ROOT / "build" / "sunsim")
    if not os.access(exe, os.X_OK):
        pytest.fail(f"the sunsim CLI is needed for the comparisons: {exe} (build it, or set SUNSIM_BINARY)")
    return exe


def run_cli(cli, *args, stdin=None, check=True):
    import sunsim

    env = dict(os.environ, SUNSIM_DATA_DIR=str(sunsim.DATA_DIR))  # the package's tables: the same paths in messages
    p = subprocess.run([cli, *args], input=stdin, capture_output=True, text=True, env=env)
    if check and p.returncode != 0:
        raise AssertionError(f"sunsim {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def read_csv(path):
    """The CSV of `sunsim run`: {column: float64 array}, each number parsed with float()."""
    header, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            if header is None:
                header = line.rstrip("\n").split(",")
                continue
            rows.append([float(x) for x in line.rstrip("\n").split(",")])
    data = np.array(rows, dtype=np.float64).reshape(len(rows), len(header))
    return header, {name: data[:, k] for k, name in enumerate(header)}


def same_bits(a, b) -> bool:
    a, b = np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and bool(np.array_equal(a.view(np.uint64), b.view(np.uint64)))
