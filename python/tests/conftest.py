"""Shared fixtures: the tests run from the project root (the paths of config/ are relative to it,
as in the CLI tests) and compare with the CLI binary, build/ftsim (or $FTSIM_CLI)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True, scope="session")
def _at_root():
    old = os.getcwd()
    os.chdir(ROOT)
    yield
    os.chdir(old)


@pytest.fixture(scope="session")
def cli():
    exe = Path(os.environ.get("FTSIM_CLI", ROOT / "build" / "ftsim"))
    assert exe.exists(), f"the CLI {exe} is not built (tools/setup.sh builds it; or set FTSIM_CLI)"

    def run(*args, check=True):
        p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, cwd=ROOT)
        if check and p.returncode != 0:
            raise AssertionError(f"ftsim {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
        return p

    return run


def read_json(path):
    with open(path) as f:
        return json.load(f)


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "wheel: builds the wheel and installs it into a fresh venv (1-3 min; "
        "python/tests/test_wheel.py)")
