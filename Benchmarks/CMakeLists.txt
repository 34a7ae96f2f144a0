# The benchmark: times and metrics of every method on real pose pairs.
add_executable(MorphBenchmark MorphBenchmark.cxx)
target_link_libraries(MorphBenchmark PRIVATE
  IsometricMorph::IsometricMorphFilters IsometricMorphCore
  VTK::IOPLY VTK::FiltersCore VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS MorphBenchmark MODULES VTK::IOPLY)

# The benchmark in quick mode (the bundled hand and cactus, 3 frames, two
# scaling rounds), its report written from its own CSVs: the benchmark cannot
# silently break.
if (BUILD_TESTING)
  find_program(SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME Benchmark.Quick
    COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/benchmark.py" --quick
      --build "${PROJECT_BINARY_DIR}" --data "${PROJECT_SOURCE_DIR}/Data"
      --out "${CMAKE_CURRENT_BINARY_DIR}/quick")
  set_tests_properties(Benchmark.Quick PROPERTIES PASS_REGULAR_EXPRESSION "benchmark: 16 results parsed, 2 scaling rounds")
endif ()
