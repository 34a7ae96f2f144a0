# Every test of this directory gets an MPI session base of its own
# (CMake/IsometricMorphTesting.cmake).
isometricmorph_isolate_mpi_sessions_at_end()

set(ISOMETRICMORPH_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")

# Core tests: plain C++, no VTK, no display.
set(core_tests ${ISOMETRICMORPH_CORE_TESTS})
if (ISOMETRICMORPH_HAVE_CHOLMOD_BUILD)
  list(APPEND core_tests TestSupernodalSolve) # the CHOLMOD build's own back-substitution
else ()
  isometricmorph_add_skipped_test(Core.TestSupernodalSolve
    "this build does not use CHOLMOD (libsuitesparse-dev not found, or ISOMETRICMORPH_USE_CHOLMOD off), so it solves with Eigen's SimplicialLDLT and has no supernodal back-substitution to test")
endif ()
foreach (test IN LISTS core_tests)
  isometricmorph_add_core_test(Core ${test})
endforeach ()

# The core fuzzer (also run under the sanitizers): every valid random case
# morphed, every planted defect refused by name.
add_executable(FuzzCore Fuzz/FuzzCore.cxx)
target_link_libraries(FuzzCore PRIVATE IsometricMorphCore)
target_include_directories(FuzzCore PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
isometricmorph_add_checked_test(NAME Core.FuzzCore EXPECT "defects refused naming the defect, 0 failures"
  COMMAND "$<TARGET_FILE:FuzzCore>" 2000 7)

# The BVH parser's fuzzer: random clips read, planted defects refused by
# name and line, mangled clips read or refused naming a line.
add_executable(FuzzBVH Fuzz/FuzzBVH.cxx)
target_link_libraries(FuzzBVH PRIVATE IsometricMorphCore)
target_include_directories(FuzzBVH PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
isometricmorph_add_checked_test(NAME Core.FuzzBVH EXPECT "refused naming the defect and its line, .*, 0 failures"
  COMMAND "$<TARGET_FILE:FuzzBVH>" 3000 7)

# The core's include layers (no include a floor up), and their picture current.
isometricmorph_add_checked_test(NAME Core.IncludeLayers EXPECT "include layers: [0-9]+ files, [0-9]+ includes, 0 problems"
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/Layers/check_layers.py"
    "${PROJECT_SOURCE_DIR}/Filters/Core" --compare "${PROJECT_SOURCE_DIR}/Documentation/includes.md")

# The filter's settings have one definition: XML ranges equal the C++
# clamps, and PrintSelf names every setting.
isometricmorph_add_checked_test(NAME Filter.SettingsAgree EXPECT "settings: [0-9]+ properties checked, 0 problems"
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/Layers/check_settings.py"
    "${PROJECT_SOURCE_DIR}/Plugin/IsometricMorph.xml"
    "IsometricMorph=${PROJECT_SOURCE_DIR}/Filters/vtkIsometricMorph.h,${PROJECT_SOURCE_DIR}/Filters/vtkIsometricMorph.cxx,${PROJECT_SOURCE_DIR}/Filters/MorphSettings.h"
    "IsometricTemporalInterpolator=${PROJECT_SOURCE_DIR}/Filters/vtkIsometricTemporalInterpolator.h,${PROJECT_SOURCE_DIR}/Filters/vtkIsometricTemporalInterpolator.cxx,${PROJECT_SOURCE_DIR}/Filters/MorphSettings.h"
    "BVHReader=${PROJECT_SOURCE_DIR}/Filters/vtkBVHReader.h,${PROJECT_SOURCE_DIR}/Filters/vtkBVHReader.cxx")

# Tests side by side never share an MPI session (IsometricMorphTesting.cmake).
isometricmorph_add_checked_test(NAME MPI.SessionsApart EXPECT "mpi sessions: [0-9]+ tests, 0 problems"
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/Layers/check_mpi_sessions.py"
    "${CMAKE_CTEST_COMMAND}" "${PROJECT_BINARY_DIR}")

add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Rendering)
add_subdirectory(GUI)
add_subdirectory(MPI)
add_subdirectory(Package)
