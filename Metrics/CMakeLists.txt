# The measures of Documentation/metrics.md, for the tests and the benchmark
# only: not part of the core the filter library ships.
add_library(IsometricMorphMetrics STATIC MorphMetrics.cxx Continuity.cxx)
target_include_directories(IsometricMorphMetrics PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(IsometricMorphMetrics PUBLIC IsometricMorphCore)
set_target_properties(IsometricMorphMetrics PROPERTIES POSITION_INDEPENDENT_CODE ON)
