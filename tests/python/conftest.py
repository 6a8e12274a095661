"""Shared set-up of the Python module's tests: ctest passes the built program's path and the
source folder in VESICLE_PROGRAM and VESICLE_SOURCE_DIR, and the module's folder in PYTHONPATH."""
import os

import pytest

# Tiny runs: icosphere level 1 (80 triangles), a few steps, no pre-relaxation beyond 5 solves.
TINY = dict(level=1, max_steps=3, pre_relax_steps=5, output_interval=1, checkpoint_interval=2)


@pytest.fixture
def program():
    return os.environ["VESICLE_PROGRAM"]


@pytest.fixture
def source_dir():
    return os.environ["VESICLE_SOURCE_DIR"]


def pytest_configure(config):
    # The tiny meshes under-resolve eps = 0.02; test_simulation.py checks that note once.
    config.addinivalue_line("filterwarnings", "ignore:note. the P2 node spacing:UserWarning")
