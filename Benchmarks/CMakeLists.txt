# The benchmark: times and metrics of every method on real pose pairs.
add_executable(MorphBenchmark MorphBenchmark.cxx)
target_link_libraries(MorphBenchmark PRIVATE
  IsometricMorph::IsometricMorphFilters IsometricMorphCore
  VTK::IOPLY VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS MorphBenchmark MODULES VTK::IOPLY)
