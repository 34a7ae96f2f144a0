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

# Open MPI 4.1 (Debian 12's) keeps one session directory per host and user
# in the temporary directory, made by the first MPI process to start and
# removed by the last to end, and a process that starts while another ends
# can fail in MPI_Init ("A call to mkdir was unable to create the desired
# directory ... File exists", open-mpi/ompi#8510). pvpython and pvbatch
# initialise MPI even when serial, so two tests run side by side (ctest -j)
# can collide, most often on a fresh machine, whose session directory comes
# and goes with every test. Every test of the calling directory gets a
# session base of its own, short (Open MPI puts sockets there) and outside
# the build tree, whose path may be long.
function(isometricmorph_isolate_mpi_sessions)
  get_property(tests DIRECTORY PROPERTY TESTS)
  string(MD5 build "${CMAKE_BINARY_DIR}")
  string(SUBSTRING "${build}" 0 8 build)
  set(temporary "$ENV{TMPDIR}")
  if (NOT temporary)
    set(temporary "/tmp")
  endif ()
  foreach (test IN LISTS tests)
    set_property(TEST "${test}" APPEND PROPERTY ENVIRONMENT
      "OMPI_MCA_orte_tmpdir_base=${temporary}/isometricmorph-${build}/${test}")
  endforeach ()
endfunction()

# At the top of each directory that adds tests: the isolation above runs at
# the directory's end, however it ends (a return() for a missing tool too).
# CMake before 3.19 cannot defer a call, and its tests share the session.
macro(isometricmorph_isolate_mpi_sessions_at_end)
  if (CMAKE_VERSION VERSION_GREATER_EQUAL 3.19)
    cmake_language(DEFER CALL isometricmorph_isolate_mpi_sessions)
  endif ()
endmacro()
