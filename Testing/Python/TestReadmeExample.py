"""The README's "Use it from Python" example runs as written and gives the right path.

readme_example.py is the example; this test checks that README.md shows it
verbatim, runs it in a fresh directory with this interpreter (and with
Debian's pvpython, which the README also names), and checks that it printed
what the README says it prints and the path.vtp it wrote. The pip
installations check the same printed value (Testing/Pip/test_readme.py).
"""
import math
import os
import re
import subprocess
import sys
import unittest

from vtkmodules.vtkCommonDataModel import VTK_POLY_LINE
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from geodesic_test_utils import field, output_path

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "readme_example.py")
README = os.path.join(HERE, "..", "..", "README.md")


PVPYTHON = "/usr/bin/pvpython"


def readme_printed():
    """The value after the example: "It prints `...`"."""
    with open(README, encoding="utf-8") as f:
        section = f.read().split("## Use it from Python", 1)[1]
    found = re.search(r"```python\n.*?```\n+It prints `([^`]*)`", section, re.S)
    return found.group(1) if found else None


class ReadmeExample(unittest.TestCase):
    def test_readme_shows_the_example(self):
        with open(README, encoding="utf-8") as f:
            readme = f.read()
        with open(EXAMPLE) as f:
            example = f.read()
        section = readme.split("## Use it from Python", 1)
        self.assertEqual(len(section), 2, "README.md has no 'Use it from Python' section")
        block = re.search(r"```python\n(.*?)```", section[1], re.S)
        self.assertIsNotNone(block, "no python code block in the section")
        self.assertEqual(block.group(1), example)

    def test_example_runs_as_written(self):
        workdir = output_path("readme_example")
        os.makedirs(workdir, exist_ok=True)
        written = os.path.join(workdir, "path.vtp")
        if os.path.exists(written):
            os.remove(written)
        result = subprocess.run([sys.executable, EXAMPLE], cwd=workdir, capture_output=True,
                                text=True, timeout=120)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIsNotNone(readme_printed(), "no 'It prints `...`' after the example")
        self.assertEqual(result.stdout.strip(), readme_printed())
        printed = float(result.stdout.strip())
        # A quarter of a great circle of radius 0.5 is pi/4; the geodesic on
        # the inscribed 64 x 32 polyhedron is a little shorter.
        self.assertLess(printed, math.pi / 4)
        self.assertGreater(printed, 0.999 * math.pi / 4)

        reader = vtkXMLPolyDataReader()
        reader.SetFileName(written)
        reader.Update()
        path = reader.GetOutput()
        self.assertGreater(path.GetNumberOfPoints(), 2)
        self.assertEqual(path.GetNumberOfCells(), 1)
        self.assertEqual(path.GetCellType(0), VTK_POLY_LINE)
        length = field(path, "GeodesicLength")
        self.assertEqual("%.12f" % length, result.stdout.strip())
        start, end = path.GetPoint(0), path.GetPoint(path.GetNumberOfPoints() - 1)
        self.assertLess(math.dist(start, (0.5, 0.0, 0.0)), 0.005)
        self.assertLess(math.dist(end, (0.0, 0.0, 0.5)), 0.005)
        arc = path.GetPointData().GetArray("ArcLength")
        self.assertAlmostEqual(arc.GetValue(path.GetNumberOfPoints() - 1), length, delta=1e-12)

    @unittest.skipUnless(os.path.exists(PVPYTHON), "no pvpython")
    def test_example_prints_the_same_in_pvpython(self):
        workdir = output_path("readme_example_pvpython")
        os.makedirs(workdir, exist_ok=True)
        result = subprocess.run([PVPYTHON, "--force-offscreen-rendering", EXAMPLE], cwd=workdir,
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.strip().splitlines()[-1], readme_printed())


if __name__ == "__main__":
    unittest.main()
