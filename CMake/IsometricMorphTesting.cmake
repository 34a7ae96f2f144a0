# How the project declares its tests. Every test is judged by its exit code;
# these add what an exit code alone cannot say.

set(_isometricmorph_run_checked "${CMAKE_CURRENT_LIST_DIR}/RunChecked.cmake")
get_filename_component(_isometricmorph_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

# The Debian python3 with numpy and matplotlib, for the Python-driven checks
# (the python3 first on PATH may be another interpreter).
find_program(SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

# The core's tests (plain C++, no VTK, no display), in the main build and,
# but for the slow real-data ones, in the sanitizer build.
set(ISOMETRICMORPH_CORE_TESTS
  TestContinuity
  TestDeformationGradient
  TestEndpoints
  TestKeyframeSpline
  TestNormalPull
  TestPaperCandidatesFaithful
  TestPolygonExactness
  TestQuasiNewton
  TestRealDataQuality
  TestRefinement
  TestRigidMotion
  TestSkeletonSynthetic
  TestSlerp
  TestStableForest
  TestTreePlacement)

# Testing/Core/<test>.cxx as the test <prefix>.<test>, on the core and the metrics.
function(isometricmorph_add_core_test prefix test)
  add_executable(${test} "${_isometricmorph_root}/Testing/Core/${test}.cxx")
  target_link_libraries(${test} PRIVATE IsometricMorphCore IsometricMorphMetrics)
  target_include_directories(${test} PRIVATE "${_isometricmorph_root}/Testing/Core")
  target_compile_definitions(${test} PRIVATE ISOMETRICMORPH_DATA_DIR="${_isometricmorph_root}/Data")
  add_test(NAME ${prefix}.${test} COMMAND ${test})
endfunction()

# A test that passes only when COMMAND exits 0 and prints a line matching
# EXPECT (its proof of having done the work). With EXPECT_FAILURE, a negative
# control: COMMAND must fail, with output matching EXPECT.
function(isometricmorph_add_checked_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "EXPECT_FAILURE" "NAME;EXPECT;REJECT" "COMMAND")
  add_test(NAME "${arg_NAME}"
    COMMAND "${CMAKE_COMMAND}" "-DEXPECT=${arg_EXPECT}" "-DEXPECT_FAILURE=${arg_EXPECT_FAILURE}"
      "-DREJECT=${arg_REJECT}" -P "${_isometricmorph_run_checked}" -- ${arg_COMMAND})
endfunction()

# A test whose optional dependency is missing: it shows in CTest's summary as
# skipped, and its output gives the reason, instead of silently not existing.
function(isometricmorph_add_skipped_test name reason)
  message(STATUS "IsometricMorph: ${name} will be skipped: ${reason}")
  add_test(NAME "${name}" COMMAND "${CMAKE_COMMAND}" -E echo "skipped: ${reason}")
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endfunction()
