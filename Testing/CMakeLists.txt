set(ISOMETRICMORPH_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")

# Core tests: plain C++, no VTK, no display.
set(core_tests
  TestDeformationGradient
  TestEndpoints
  TestPaperCandidatesFaithful
  TestPolygonExactness
  TestRealDataQuality
  TestRefinement
  TestRigidMotion
  TestSkeletonSynthetic
  TestSlerp
  TestTreePlacement)
if (ISOMETRICMORPH_HAVE_CHOLMOD_BUILD)
  list(APPEND core_tests TestSupernodalSolve) # the CHOLMOD build's own back-substitution
else ()
  isometricmorph_add_skipped_test(Core.TestSupernodalSolve
    "this build does not use CHOLMOD (libsuitesparse-dev not found, or ISOMETRICMORPH_USE_CHOLMOD off), so it solves with Eigen's SimplicialLDLT and has no supernodal back-substitution to test")
endif ()
foreach (test IN LISTS core_tests)
  add_executable(${test} Core/${test}.cxx)
  target_link_libraries(${test} PRIVATE IsometricMorphCore)
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
  target_compile_definitions(${test} PRIVATE ISOMETRICMORPH_DATA_DIR="${ISOMETRICMORPH_DATA_DIR}")
  add_test(NAME Core.${test} COMMAND ${test})
endforeach ()

# The core fuzzer (also run under the sanitizers): every valid random case
# morphed, every planted defect refused by name.
add_executable(FuzzCore Fuzz/FuzzCore.cxx)
target_link_libraries(FuzzCore PRIVATE IsometricMorphCore)
target_include_directories(FuzzCore PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
isometricmorph_add_checked_test(NAME Core.FuzzCore EXPECT "defects refused naming the defect, 0 failures"
  COMMAND "$<TARGET_FILE:FuzzCore>" 2000 7)

add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Rendering)
add_subdirectory(GUI)
