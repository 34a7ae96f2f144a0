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
if (TARGET IsometricMorphCore AND ISOMETRICMORPH_HAVE_CHOLMOD_BUILD)
  list(APPEND core_tests TestSupernodalSolve) # the CHOLMOD build's own back-substitution
endif ()
foreach (test IN LISTS core_tests)
  add_executable(${test} Core/${test}.cxx)
  target_link_libraries(${test} PRIVATE IsometricMorphCore)
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
  target_compile_definitions(${test} PRIVATE ISOMETRICMORPH_DATA_DIR="${ISOMETRICMORPH_DATA_DIR}")
  add_test(NAME Core.${test} COMMAND ${test})
endforeach ()

add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Rendering)
add_subdirectory(GUI)
