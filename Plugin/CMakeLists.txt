# The ParaView face of the product: the server-manager XML over the VTK
# module built from ../Filters, and (in the GUI) a start-up class that gives
# the deviation array a sensible colour map.
set(interfaces)
set(sources)
if (PARAVIEW_USE_QT)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqIsometricMorphStarter
    STARTUP onStartup
    SHUTDOWN onShutdown
    INTERFACES interfaces
    SOURCES sources)
  list(APPEND sources pqIsometricMorphStarter.cxx pqIsometricMorphStarter.h)
endif ()

paraview_add_plugin(IsometricMorph
  VERSION "${PROJECT_VERSION}"
  MODULES IsometricMorph::IsometricMorphFilters
  UI_INTERFACES ${interfaces}
  SOURCES ${sources}
  SERVER_MANAGER_XML IsometricMorph.xml)
if (PARAVIEW_USE_QT)
  set_target_properties(IsometricMorph PROPERTIES AUTOMOC ON)
  target_link_libraries(IsometricMorph PRIVATE Qt5::Core ParaView::RemotingSettings)
endif ()
