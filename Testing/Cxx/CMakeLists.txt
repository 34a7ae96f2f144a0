# VTK-level tests of vtkIsometricMorph (no rendering).
set(vtk_tests
  TestHardCases
  TestMorphBadInput
  TestMorphTimeSteps
  TestSkeletonMorph)
foreach (test IN LISTS vtk_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE
    IsometricMorph::IsometricMorphFilters VTK::IOPLY VTK::IOXML VTK::FiltersCore VTK::FiltersGeneral VTK::CommonTransforms
    VTK::CommonExecutionModel VTK::CommonDataModel)
  target_include_directories(${test} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core") # TestChecks.h
  target_compile_definitions(${test} PRIVATE ISOMETRICMORPH_DATA_DIR="${ISOMETRICMORPH_DATA_DIR}")
  vtk_module_autoinit(TARGETS ${test} MODULES VTK::IOPLY VTK::IOXML)
  add_test(NAME Filter.${test} COMMAND ${test})
endforeach ()

# The C++ example program, run on the bundled horse.
add_test(NAME Example.MorphPLY
  COMMAND MorphPLY "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-0001.ply"
                   "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-0020.ply"
                   "${CMAKE_CURRENT_BINARY_DIR}/MorphPLY/horse" 5)
set_tests_properties(Example.MorphPLY PROPERTIES PASS_REGULAR_EXPRESSION "wrote 5 frames")

# Install the project into the build tree, then configure and build an
# outside CMake project against that install and run it.
add_test(NAME Install.OutsideProject
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Install
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/Install
    -DVTK_DIR=${VTK_DIR}
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DDATA_DIR=${ISOMETRICMORPH_DATA_DIR}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/RunInstallTest.cmake")
set_tests_properties(Install.OutsideProject PROPERTIES PASS_REGULAR_EXPRESSION "outside project morphed 8431 points")
