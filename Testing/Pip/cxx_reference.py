"""Runs the comparison cases and bad inputs of pip_cases.py through the C++
vtkSurfaceGeodesicPath (the compiled module of the CMake build) and writes
what it produced, for the pip package's tests to compare against:

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 cxx_reference.py OUT_DIR

OUT_DIR/paths.npz: "<case>/<array>" for each case's output arrays (and
"default_<input>/<array>" for the runs without endpoints);
OUT_DIR/messages.json: the errors and warnings of each bad input, the
filter's defaults, its default endpoints on each DEFAULT_INPUTS, and each
case's Length Annotation text and Endpoints cell count (the Endpoints'
points and WaypointIndex go to paths.npz as "<case>/markers" and
"<case>/WaypointIndex").
"""
import json
import os
import sys

import numpy as np

import surfacegeodesics
from surfacegeodesics import vtkSurfaceGeodesicPath

import pip_cases


def main(out_dir):
    if surfacegeodesics.IMPLEMENTATION != "compiled":
        sys.exit("cxx_reference.py: the compiled VTK module did not load (%s)" % surfacegeodesics.IMPLEMENTATION)
    os.makedirs(out_dir, exist_ok=True)
    arrays, extra = {}, {}
    for case in pip_cases.comparison_cases():
        geodesic, output = pip_cases.run(vtkSurfaceGeodesicPath, case)
        outputs = pip_cases.extra_outputs(geodesic)
        for name, values in dict(pip_cases.output_arrays(output), markers=outputs.pop("markers"),
                                 WaypointIndex=outputs.pop("WaypointIndex")).items():
            arrays["%s/%s" % (case["name"], name)] = values
        extra[case["name"]] = outputs
    default_endpoints = {}
    for name in pip_cases.DEFAULT_INPUTS:
        output, default_endpoints[name] = pip_cases.run_default_endpoints(vtkSurfaceGeodesicPath, name)
        for key, values in pip_cases.output_arrays(output).items():
            arrays["default_%s/%s" % (name, key)] = values
    np.savez(os.path.join(out_dir, "paths.npz"), **arrays)
    messages = {}
    for name in pip_cases.BAD_INPUTS:
        errors, warnings, points, annotation = pip_cases.run_bad_input(vtkSurfaceGeodesicPath, name)
        messages[name] = {"errors": errors, "warnings": warnings, "points": points, "annotation": annotation}
    with open(os.path.join(out_dir, "messages.json"), "w") as f:
        json.dump({"bad_inputs": messages, "defaults": pip_cases.defaults(vtkSurfaceGeodesicPath),
                   "default_endpoints": default_endpoints, "extra_outputs": extra}, f, indent=1)
    print("cxx_reference: %d cases, %d bad inputs -> %s" % (len(pip_cases.comparison_cases()), len(messages), out_dir))


if __name__ == "__main__":
    main(sys.argv[1])
