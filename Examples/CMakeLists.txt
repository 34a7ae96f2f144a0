# A small C++ program using vtkIsometricMorph in a plain VTK pipeline.
add_executable(MorphPLY MorphPLY.cxx)
target_link_libraries(MorphPLY PRIVATE
  IsometricMorph::IsometricMorphFilters VTK::IOPLY VTK::IOXML VTK::CommonExecutionModel)
vtk_module_autoinit(TARGETS MorphPLY MODULES VTK::IOPLY VTK::IOXML)
