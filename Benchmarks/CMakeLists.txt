# The benchmark: times and metrics of every method on real pose pairs.
add_executable(MorphBenchmark MorphBenchmark.cxx)
target_link_libraries(MorphBenchmark PRIVATE
  IsometricMorph::IsometricMorphFilters IsometricMorphCore IsometricMorphMetrics
  VTK::IOPLY VTK::FiltersCore VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS MorphBenchmark MODULES VTK::IOPLY)

# The benchmark in quick mode (the bundled hand and cactus, 3 frames, two
# scaling rounds), its report written from its own CSVs: the benchmark cannot
# silently break.
if (BUILD_TESTING)
  # Every test here gets an MPI session base of its own (CMake/IsometricMorphTesting.cmake).
  isometricmorph_isolate_mpi_sessions_at_end()
  isometricmorph_add_checked_test(NAME Benchmark.Quick
    EXPECT "benchmark: 16 results parsed, 2 scaling rounds, 60 continuity rows, 2 cost rounds, 12 acceleration rows, 35 coarse-start rows"
    COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/benchmark.py" --quick
      --build "${PROJECT_BINARY_DIR}" --data "${PROJECT_SOURCE_DIR}/Data"
      --out "${CMAKE_CURRENT_BINARY_DIR}/quick")
  # A missed target fails the benchmark and is named: the committed results
  # with one frame made ten times slower.
  isometricmorph_add_checked_test(NAME Benchmark.missed-target-is-reported
    EXPECT "report exited with 1 and named the slowed target"
    COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/check_missed_target.py"
      "${PROJECT_SOURCE_DIR}/Documentation/benchmark/results.csv" "${CMAKE_CURRENT_BINARY_DIR}/missed")
endif ()

# Continuity in the poses: how far each method's frame moves under noise on
# the target (Metrics/Continuity.h), for the report.
add_executable(MeasureContinuity MeasureContinuity.cxx)
target_link_libraries(MeasureContinuity PRIVATE IsometricMorphCore IsometricMorphMetrics)
target_include_directories(MeasureContinuity PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core") # PlyMesh.h

# The refinement's accelerations side by side: Anderson and quasi-Newton.
add_executable(CompareAccelerations CompareAccelerations.cxx)
target_link_libraries(CompareAccelerations PRIVATE IsometricMorphCore IsometricMorphMetrics)
target_include_directories(CompareAccelerations PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core") # PlyMesh.h

# Where a morph's Q - Q* comes from: its edges' excess, and how much of it
# lies near the places where the poses are far from isometric.
add_executable(IsometryExcess IsometryExcess.cxx)
target_link_libraries(IsometryExcess PRIVATE IsometricMorphCore IsometricMorphMetrics)
target_include_directories(IsometryExcess PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core") # PlyMesh.h

# The coarse-to-fine start against the default's (issue 15's candidate).
add_executable(CompareCoarseStart CompareCoarseStart.cxx)
target_link_libraries(CompareCoarseStart PRIVATE IsometricMorphCore IsometricMorphMetrics
  VTK::FiltersCore VTK::CommonCore VTK::CommonDataModel)
target_include_directories(CompareCoarseStart PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core") # PlyMesh.h
