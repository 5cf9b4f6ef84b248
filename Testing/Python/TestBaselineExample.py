"""Runs the README's baseline example (baseline_example.py) as written: the
first run records a baseline and passes, the second compares and passes,
and after the baseline is perturbed (one point moved by 1e-3) it fails with
the Hausdorff explanation and exit status 1.

    /usr/bin/python3 TestBaselineExample.py   (PYTHONPATH: the build's site-packages)
"""
import os
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.environ.get("SURFACEGEODESICS_TEST_OUTPUT_DIR", ".")

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(baseline):
    done = subprocess.run([sys.executable, os.path.join(HERE, "baseline_example.py"), baseline],
                          capture_output=True, text=True, timeout=120)
    print("$ baseline_example.py %s -> exit %d\n%s%s" % (baseline, done.returncode, done.stdout,
                                                         done.stderr))
    return done


os.makedirs(OUT, exist_ok=True)
baseline = os.path.join(OUT, "example_baseline.vtp")
if os.path.exists(baseline):
    os.remove(baseline)

first = run(baseline)
check(first.returncode == 0, "the first run records and passes")
check("recorded the baseline" in first.stdout, "the first run says it recorded the baseline")
check("PASS: the result matches the baseline" in first.stdout, "the first run passes")
check(os.path.isfile(baseline), "the baseline file exists")

second = run(baseline)
check(second.returncode == 0 and "recorded" not in second.stdout, "the second run only compares")
check("PASS:" in second.stdout, "the second run passes")

# A reviewer's nightmare: the baseline moved by 1e-3 at one point.
reader = vtkXMLPolyDataReader()
reader.SetFileName(baseline)
reader.Update()
data = reader.GetOutput()
k = data.GetNumberOfPoints() // 2
x = data.GetPoint(k)
data.GetPoints().SetPoint(k, x[0], x[1], x[2] + 1e-3)
writer = vtkXMLPolyDataWriter()
writer.SetInputData(data)
writer.SetFileName(baseline)
writer.SetDataModeToBinary()
check(writer.Write() == 1, "wrote the perturbed baseline")

third = run(baseline)
check(third.returncode == 1, "the perturbed baseline fails with exit status 1")
check(third.stdout.startswith("FAIL: the result differs from the baseline"), "the report says FAIL")
check("Hausdorff distance: the polylines are " in third.stdout and
      "The worst deviation is baseline point %d " % k in third.stdout,
      "the report names the check and the perturbed point")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
