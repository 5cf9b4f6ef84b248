# The ParaView plugin: client/server wrapping of the (already built) module
# SurfaceGeodesics::FiltersGeodesic and the server-manager XML of its filter.
# XML_DOCUMENTATION (on by default with a Qt ParaView) generates the help
# pages from the XML's Documentation elements (needs qtxmlpatterns5-dev-tools).
paraview_add_plugin(SurfaceGeodesics
  VERSION            "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
  MODULES            SurfaceGeodesics::FiltersGeodesic
  SERVER_MANAGER_XML SurfaceGeodesicPath.xml
  XML_DOCUMENTATION  ON)

# ParaView 5.11's documentation rules depend on the list of XML files, not on
# their contents, and the help collection (.qch, compiled into the plugin) not
# on the pages: without this, editing the XML leaves stale help behind.
set(_help "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
if (TARGET SurfaceGeodesics_doc AND TARGET SurfaceGeodesics_qch)
  add_custom_command(OUTPUT "${_help}/SurfaceGeodesics_doc.xslt" APPEND
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/SurfaceGeodesicPath.xml")
  add_custom_command(OUTPUT "${_help}/SurfaceGeodesics.qch" APPEND
    DEPENDS "${_help}/SurfaceGeodesics_doc.xslt")
endif ()
