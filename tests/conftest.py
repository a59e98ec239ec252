"""Shared fixtures: the shipped robots are loaded once per test session."""

import numpy as np
import pytest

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
