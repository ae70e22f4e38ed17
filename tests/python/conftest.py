"""Shared fixtures of the Python tests (ctest python.<file> runs each file; README "Python").

ctest sets the environment: PYTHONPATH (build/<preset>/python), TIREWEAR_BINARY (the command
line), TIREWEAR_SOURCE_DIR (the checkout) and TIREWEAR_DATA_DIR (the external data folder).
Run by hand from the checkout:

    PYTHONPATH=build/release/python /usr/bin/python3 -m pytest -q tests/python
"""

import os
import pathlib

import pytest

ROOT = pathlib.Path(os.environ.get("TIREWEAR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def repo_root():
    """The checkout's root."""
    return ROOT


@pytest.fixture(scope="session")
def tirewear_binary():
    """The command-line program."""
    path = pathlib.Path(os.environ.get("TIREWEAR_BINARY", ROOT / "build" / "release" / "tirewear"))
    if not path.exists():
        pytest.fail(f"no tirewear binary at {path}: build first (cmake --build --preset release)")
    return path


@pytest.fixture(scope="session")
def data_dir():
    """The external data folder (TIREWEAR_DATA_DIR, which ctest sets from the CMake cache
    variable of the same name); None where it is unset or absent: tests needing it skip."""
    value = os.environ.get("TIREWEAR_DATA_DIR", "")
    return pathlib.Path(value) if value and pathlib.Path(value).is_dir() else None
