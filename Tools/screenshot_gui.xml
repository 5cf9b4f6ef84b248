<?xml version="1.0" ?>
<!-- QtTesting events for Tools/make-screenshots.sh, played after
     Tools/screenshot_gui.py: widen the dock column (drag the separator on the
     right of the Properties panel), give the Properties panel more height
     (drag the separator under the Pipeline Browser up), then save the path
     to $PARAVIEW_TEST_ROOT/path.vtk, which tells the script that the window
     is ready for the screenshot. Coordinates are those of the 1600x1000
     main window of ParaView 5.11's default layout. -->
<pqevents>
  <pqevent object="pqClientMainWindow" command="mousePress" arguments="1,1,0,297,600" />
  <pqevent object="pqClientMainWindow" command="mouseMove" arguments="1,1,0,420,600" />
  <pqevent object="pqClientMainWindow" command="mouseMove" arguments="1,1,0,540,600" />
  <pqevent object="pqClientMainWindow" command="mouseRelease" arguments="1,0,0,540,600" />
  <pqevent object="pqClientMainWindow" command="mousePress" arguments="1,1,0,150,437" />
  <pqevent object="pqClientMainWindow" command="mouseMove" arguments="1,1,0,150,330" />
  <pqevent object="pqClientMainWindow" command="mouseMove" arguments="1,1,0,150,250" />
  <pqevent object="pqClientMainWindow" command="mouseRelease" arguments="1,0,0,150,250" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileSaveData" />
  <pqevent object="pqClientMainWindow/FileSaveDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/path.vtk" />
  <pqevent object="pqClientMainWindow/WriterSettingsDialog/widget/OKButton" command="activate" arguments="" />
</pqevents>
