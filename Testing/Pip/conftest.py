"""Fixtures of the pip package's tests (pytest, in a virtual environment with
the wheel, pip vtk and pyvista; Tools/run-pip-tests.sh makes them).

cxx_reference runs the same inputs through the C++ filter of the CMake build
(SURFACEGEODESICS_BUILD_DIR, default build/) in /usr/bin/python3, once per
session."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pip_cases  # noqa: E402

BUILD_DIR = os.environ.get("SURFACEGEODESICS_BUILD_DIR", os.path.join(pip_cases.ROOT, "build"))
SYSTEM_PYTHON = os.environ.get("SURFACEGEODESICS_SYSTEM_PYTHON", "/usr/bin/python3")


def build_site_packages():
    path = os.path.join(BUILD_DIR, "lib", "python3.11", "site-packages")
    if not os.path.isdir(os.path.join(path, "surfacegeodesics")):
        pytest.fail("no CMake build with the compiled filter at %s: build it first (Tools/run-tests.sh)" % BUILD_DIR)
    return path


class Reference:
    def __init__(self, directory):
        self.paths = np.load(os.path.join(directory, "paths.npz"))
        with open(os.path.join(directory, "messages.json")) as f:
            table = json.load(f)
        self.bad_inputs = table["bad_inputs"]
        self.defaults = table["defaults"]
        self.default_endpoints = table["default_endpoints"]
        self.extra_outputs = table["extra_outputs"]

    def arrays(self, case_name):
        prefix = case_name + "/"
        return {k[len(prefix):]: self.paths[k] for k in self.paths.files if k.startswith(prefix)}


@pytest.fixture(scope="session")
def cxx_reference(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("cxx_reference"))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([build_site_packages(), HERE]))
    env.pop("SURFACEGEODESICS_IMPLEMENTATION", None)
    result = subprocess.run([SYSTEM_PYTHON, os.path.join(HERE, "cxx_reference.py"), out], env=env,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    return Reference(out)


def assert_same_output(actual, expected, name):
    """Same point count and cells, lengths and coordinates within 1e-12, same
    elements (polygons included: both filters triangulate them with the
    core, not with VTK's ear cut, whose corner order depends on its version)."""
    assert len(actual["points"]) == len(expected["points"]), name
    assert list(actual["cell_sizes"]) == list(expected["cell_sizes"]), name
    for key in ("GeodesicLength", "InitialPathLength"):
        assert abs(actual[key][0] - expected[key][0]) <= 1e-12 * max(1.0, expected[key][0]), (name, key)
    for key in ("Iterations", "LocallyShortest", "ElementType", "ElementId", "ElementVertices",
                "vtkOriginalPointIds"):
        np.testing.assert_array_equal(actual[key], expected[key], err_msg="%s %s" % (name, key))
    for key in ("points", "ArcLength", "ParametricCoordinates"):
        np.testing.assert_allclose(actual[key], expected[key], rtol=0, atol=1e-12, err_msg="%s %s" % (name, key))
