<?xml version="1.0" ?>
<!-- QtTesting events played by paraview for TestPluginGuiApply.py (which
     runs xdotool and ImageMagick's import beside it): Apply the OBJ reader
     opened with data=spot.obj, pick Surface Geodesic Path from the Filters
     menu and Apply it with its defaults; wait while the driver looks at the
     window, moves the mouse over the surface and presses P; Apply again;
     wait for the driver's second screenshot; save the path as legacy VTK to
     $PARAVIEW_TEST_ROOT/gui-apply-path.vtk for the checks. -->
<pqevents>
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Geodesics" command="activate" arguments="SurfaceGeodesicPath" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="20000" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="8000" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileSaveData" />
  <pqevent object="pqClientMainWindow/FileSaveDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/gui-apply-path.vtk" />
  <pqevent object="pqClientMainWindow/WriterSettingsDialog/widget/OKButton" command="activate" arguments="" />
</pqevents>
