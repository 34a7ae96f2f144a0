# A small C++ program using vtkIsometricMorph in a plain VTK pipeline.
add_executable(MorphPLY MorphPLY.cxx)
target_link_libraries(MorphPLY PRIVATE
  IsometricMorph::IsometricMorphFilters VTK::IOPLY VTK::IOXML VTK::CommonExecutionModel)
vtk_module_autoinit(TARGETS MorphPLY MODULES VTK::IOPLY VTK::IOXML)

# A keyframe series (.pvd) resampled by vtkIsometricTemporalInterpolator;
# ParaView's .pvd reader comes with the ParaView this is built against.
add_executable(MorphSequence MorphSequence.cxx)
target_link_libraries(MorphSequence PRIVATE
  IsometricMorph::IsometricMorphFilters ParaView::VTKExtensionsIOCore VTK::IOXML VTK::CommonExecutionModel)
vtk_module_autoinit(TARGETS MorphSequence MODULES VTK::IOXML ParaView::VTKExtensionsIOCore)
