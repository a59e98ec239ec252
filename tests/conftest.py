"""Shared fixtures: the shipped robots are loaded once per test session. Fitted sphere models are
cached in a folder of the test session, not in the user's cache."""

import atexit
import os
import shutil
import tempfile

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
