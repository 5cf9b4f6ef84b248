"""Startup script of the GUI test (paraview --script=TestPluginGui.py, see
run-gui-test.sh): runs inside the paraview GUI, which has loaded the plugin
with --plugins. Opens the mesh SURFACEGEODESICS_GUI_MESH, applies Surface
Geodesic Path from Python, checks it against the Python wrapping of the
filter (surfacegeodesics on PYTHONPATH), then leaves the mesh as the active
source for TestPluginGuiMenu.xml, which applies the filter again from the
Filters menu and saves its output. Writes "passed" or the failures to
SURFACEGEODESICS_GUI_RESULT: the GUI does not turn a script error into an
exit code.
"""
import math
import os
import traceback

result_file = os.environ["SURFACEGEODESICS_GUI_RESULT"]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run():
    import paraview.simple as pvs
    from paraview import servermanager

    check(hasattr(pvs, "SurfaceGeodesicPath"),
          "the GUI loaded the plugin (paraview.simple.SurfaceGeodesicPath exists)")
    mesh = os.environ["SURFACEGEODESICS_GUI_MESH"]
    reader = pvs.XMLPolyDataReader(registrationName=os.path.basename(mesh), FileName=[mesh])
    view = pvs.GetActiveViewOrCreate("RenderView")
    pvs.Show(reader, view)
    pvs.Render(view)

    path = pvs.SurfaceGeodesicPath(registrationName="PythonPath", Input=reader)
    from surfacegeodesics import vtkSurfaceGeodesicPath
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    direct_reader = vtkXMLPolyDataReader()
    direct_reader.SetFileName(mesh)
    direct = vtkSurfaceGeodesicPath()
    direct.SetInputConnection(direct_reader.GetOutputPort())
    direct_reader.Update()
    defaults = list(direct.GetDefaultStartPoint()), list(direct.GetDefaultEndPoint())
    check(list(path.StartPoint) == defaults[0],
          "StartPoint defaults to the filter's default start %s: %s"
          % (defaults[0], list(path.StartPoint)))
    check(list(path.EndPoint) == defaults[1],
          "EndPoint defaults to the filter's default end %s: %s"
          % (defaults[1], list(path.EndPoint)))
    pvs.Show(path, view)
    pvs.Render(view)
    data = servermanager.Fetch(path)
    length = data.GetFieldData().GetArray("GeodesicLength").GetValue(0)

    direct.UseCoordinatesOn()
    direct.SetStartPoint(defaults[0])
    direct.SetEndPoint(defaults[1])
    direct.Update()
    expected = direct.GetOutput().GetFieldData().GetArray("GeodesicLength").GetValue(0)
    check(math.fabs(length - expected) <= 1e-9 * expected,
          "GUI path length %r equals the Python wrapping's %r" % (length, expected))
    check(data.GetNumberOfPoints() == direct.GetOutput().GetNumberOfPoints(),
          "same number of points: %d, %d"
          % (data.GetNumberOfPoints(), direct.GetOutput().GetNumberOfPoints()))
    check(data.GetNumberOfCells() == 1 and data.GetCellType(0) == 4, "one VTK_POLY_LINE")

    # The menu entry the XML test uses: category "Geodesics".
    hints = path.SMProxy.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "Geodesics",
          "the filter is in the Filters menu under Geodesics")

    # Leave the mesh active, for the Filters menu in TestPluginGuiMenu.xml.
    pvs.Delete(path)
    pvs.SetActiveSource(reader)
    pvs.Render(view)


try:
    run()
except Exception:  # any error must reach the result file
    failures.append("exception:\n" + traceback.format_exc())
with open(result_file, "w") as f:
    f.write("passed\n" if not failures else "FAILED\n" + "\n".join(failures) + "\n")
