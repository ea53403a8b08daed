# Shared fixtures of the Python module's tests (docs/python.md). ctest runs them with
# PYTHONPATH at the built module and INCONTACT_CLI / INCONTACT_SOURCE_DIR set
# (tests/python/CMakeLists.txt).
import csv
import os
import pathlib

import numpy as np
import pytest

import incontact

SOURCE = pathlib.Path(os.environ.get("INCONTACT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUTTON = SOURCE / "fixtures" / "demos" / "button"


def read_demo(path):
    """A demonstration CSV as a dict of arrays, each number read by float() (correctly rounded,
    as the C++ reader's strtod)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    col = {name: k for k, name in enumerate(header)}
    demo = {
        "t": values[:, col["t"]].copy(),
        "position": values[:, [col["x"], col["y"], col["z"]]].copy(),
        "quaternion": values[:, [col["qw"], col["qx"], col["qy"], col["qz"]]].copy(),
        "force": values[:, [col["fx"], col["fy"], col["fz"]]].copy(),
    }
    if "tx" in col:
        demo["torque"] = values[:, [col["tx"], col["ty"], col["tz"]]].copy()
    return demo


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("INCONTACT_CLI")
    if not path:
        pytest.fail("INCONTACT_CLI is not set: run these tests through ctest (tests/python/CMakeLists.txt)")
    return path


@pytest.fixture(scope="session")
def button_files():
    files = sorted(BUTTON.glob("*.csv"))
    assert len(files) == 4
    return files


@pytest.fixture(scope="session")
def button_demos(button_files):
    return [read_demo(f) for f in button_files]


@pytest.fixture(scope="session")
def button_model():
    return incontact.load_model(str(SOURCE / "fixtures" / "models" / "button.model"))


def as_array(demo):
    """The (T, 11) array form of a dict demonstration."""
    return np.column_stack([demo["t"], demo["position"], demo["quaternion"], demo["force"]])
