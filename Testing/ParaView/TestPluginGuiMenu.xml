<?xml version="1.0" ?>
<!-- QtTesting events played by the paraview GUI (run-gui-test.sh): with the
     mesh active (TestPluginGui.py), apply Surface Geodesic Path from the
     Filters menu's Geodesics category with its default properties, check
     that Apply went through, and save the output as legacy VTK (the XML
     writer's raw appended data does not read back with Debian 12's expat)
     to $PARAVIEW_TEST_ROOT/gui-path.vtk for TestPluginGuiCheck.py. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Geodesics" command="activate" arguments="SurfaceGeodesicPath" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileSaveData" />
  <pqevent object="pqClientMainWindow/FileSaveDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/gui-path.vtk" />
  <pqevent object="pqClientMainWindow/WriterSettingsDialog/widget/OKButton" command="activate" arguments="" />
</pqevents>
