"""The ParaView Python plugin in Debian's pvpython, with the package from
`pip install --target` (SURFACEGEODESICS_PARAVIEW_SITE, set by
Tools/run-pip-tests.sh): the C++ plugin's defaults and the C++ filter's
paths, Length Annotation and Endpoints outputs."""
import json
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SITE = os.environ.get("SURFACEGEODESICS_PARAVIEW_SITE")
CASES = ["terrain_picked", "terrain_waypoint_ids", "sphere_vertices", "torus_closed_loop"]


@pytest.fixture(scope="module")
def plugin_report():
    if not SITE or not shutil.which("pvpython"):
        pytest.skip("needs pvpython and SURFACEGEODESICS_PARAVIEW_SITE (Tools/run-pip-tests.sh sets it)")
    env = dict(os.environ, PYTHONPATH=SITE)
    result = subprocess.run(["pvpython", os.path.join(HERE, "paraview_plugin_check.py")] + CASES,
                            env=env, capture_output=True, text=True, timeout=300)
    lines = [line for line in result.stdout.splitlines() if line.startswith("PLUGIN-REPORT ")]
    assert result.returncode == 0 and lines, result.stdout + result.stderr
    return json.loads(lines[-1][len("PLUGIN-REPORT "):])


def test_plugin_uses_the_python_filter_with_the_cxx_plugins_defaults(plugin_report):
    assert plugin_report["implementation"] == "python"
    defaults, bounds = plugin_report["defaults"], plugin_report["bounds"]
    assert defaults["UseCoordinates"] == 1 and defaults["Global"] == 1
    assert (defaults["StartVertex"], defaults["EndVertex"]) == (0, 1)
    # Start and End Point default to the far-apart points on the largest piece.
    start, end = plugin_report["default_points"]
    assert defaults["StartPoint"] == start and defaults["EndPoint"] == end
    assert start != bounds[0::2] and start != end
    assert (defaults["MaximumIterations"], defaults["ConvergenceTolerance"]) == (10000, 0)
    assert defaults["WaypointIds"] == []


@pytest.mark.parametrize("name", CASES)
def test_plugin_paths_match_the_cxx_filter(name, plugin_report, cxx_reference):
    actual = plugin_report["cases"][name]
    expected = cxx_reference.arrays(name)
    assert actual["points"] == len(expected["points"])
    assert abs(actual["GeodesicLength"] - expected["GeodesicLength"][0]) <= 1e-12 * max(1, actual["GeodesicLength"])
    assert max(abs(a - b) for a, b in zip(actual["ArcLength"], expected["ArcLength"])) <= 1e-12
    # The Length Annotation and Endpoints outputs (ports 1 and 2) of the proxy.
    assert plugin_report["output_ports"] == 3
    assert actual["annotation"] == cxx_reference.extra_outputs[name]["annotation"]
    assert actual["endpoints"] == len(expected["markers"]) >= 2
