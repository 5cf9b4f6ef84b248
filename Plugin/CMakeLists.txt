# The ParaView plugin: client/server wrapping of the (already built) module
# SurfaceGeodesics::FiltersGeodesic and the server-manager XML of its filter.
# XML_DOCUMENTATION (on by default with a Qt ParaView) generates the help
# pages from the XML's Documentation elements (needs qtxmlpatterns5-dev-tools).
paraview_add_plugin(SurfaceGeodesics
  VERSION            "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
  MODULES            SurfaceGeodesics::FiltersGeodesic
  SERVER_MANAGER_XML SurfaceGeodesicPath.xml
  XML_DOCUMENTATION  ON)
