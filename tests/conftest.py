"""Shared fixtures: the shipped robots are loaded once per test session. Fitted sphere models are
cached in a folder of the test session, not in the user's cache. Before any test, the compiled
kernels (collision, and the compiled planners') are compiled or loaded once, in this process, and the
time a fresh process takes to load them is measured: `_limits.subprocess_timeout_s()` derives the
bound of every test's subprocess from it (a cold compile under load is no failure)."""

import atexit
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest

_CACHE = None if "HARVESTBENCH_CACHE" in os.environ else tempfile.mkdtemp(prefix="harvestbench-test-cache-")
if _CACHE:
    os.environ["HARVESTBENCH_CACHE"] = _CACHE
    # removed when the process ends, however it ends (an import error below skips pytest_sessionfinish)
    atexit.register(shutil.rmtree, _CACHE, True)


def pytest_sessionfinish(session, exitstatus):
    if _CACHE:
        shutil.rmtree(_CACHE, ignore_errors=True)

import harvestbench as hb


_LOAD_KERNELS = ("from harvestbench.benchmark._run import load_compiled_planners; "
                 "load_compiled_planners(['rrt_connect_native', 'rrt_connect_portfolio', 'astar_native'])")


@pytest.fixture(scope="session", autouse=True)
def compiled_kernels():
    """Compile (a fresh install) or load every compiled kernel once, before the first test, so that no
    test is charged with it; then measure a fresh process loading them (what every subprocess of a
    test pays first) for `_limits.subprocess_timeout_s`."""
    import _limits

    exec(_LOAD_KERNELS, {})
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", _LOAD_KERNELS], check=True, capture_output=True, timeout=3600)
    _limits.measured_start_s = time.perf_counter() - t0


@pytest.fixture(scope="session")
def planar():
    return hb.load_robot("planar_2r")


@pytest.fixture(scope="session")
def rv_e2():
    return hb.load_robot("rv_e2")


@pytest.fixture(scope="session")
def rv_e2_slide():
    return hb.load_robot("rv_e2_slide")


@pytest.fixture
def rng():
    return np.random.default_rng(0)
