# The ParaView plugin: client/server wrapping of the (already built) module
# SurfaceGeodesics::FiltersGeodesic and the server-manager XML of its filter.
# XML_DOCUMENTATION (on by default with a Qt ParaView) generates the help
# pages from the XML's Documentation elements (needs qtxmlpatterns5-dev-tools).
# With the Qt GUI: the auto-start behaviour pqSurfaceGeodesicPathDisplay,
# which styles the filter's outputs in the render view (see its header).
set(_ui_interfaces)
set(_ui_sources)
if (PARAVIEW_USE_QT)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqSurfaceGeodesicPathDisplay
    INTERFACES _ui_interfaces
    SOURCES    _ui_sources)
  list(APPEND _ui_sources
    pqSurfaceGeodesicPathDisplay.cxx
    pqSurfaceGeodesicPathDisplay.h)
endif ()

paraview_add_plugin(SurfaceGeodesics
  VERSION            "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
  MODULES            SurfaceGeodesics::FiltersGeodesic
  SERVER_MANAGER_XML SurfaceGeodesicPath.xml
  UI_INTERFACES      ${_ui_interfaces}
  SOURCES            ${_ui_sources}
  XML_DOCUMENTATION  ON)
if (PARAVIEW_USE_QT)
  target_link_libraries(SurfaceGeodesics
    PRIVATE
      ParaView::pqApplicationComponents
      ParaView::RemotingServerManager
      ParaView::RemotingViews)
endif ()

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
