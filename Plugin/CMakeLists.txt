# The ParaView face of the product: the server-manager XML over the VTK
# module built from ../Filters.
paraview_add_plugin(IsometricMorph
  VERSION "${PROJECT_VERSION}"
  MODULES IsometricMorph::IsometricMorphFilters
  SERVER_MANAGER_XML IsometricMorph.xml)
