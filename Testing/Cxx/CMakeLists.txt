# VTK-level tests of vtkIsometricMorph (no rendering).
# Every test of this directory gets an MPI session base of its own
# (CMake/IsometricMorphTesting.cmake).
isometricmorph_isolate_mpi_sessions_at_end()
set(vtk_tests
  TestHardCases
  TestMorphBadInput
  TestMorphTimeSteps
  TestPosesInPlace
  TestTemporalInterpolator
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

# The BVH reader on the bundled walk clip, and on bad files it writes.
add_executable(TestBVHReader TestBVHReader.cxx)
target_link_libraries(TestBVHReader PRIVATE
  IsometricMorph::IsometricMorphFilters VTK::IOXML VTK::FiltersCore VTK::FiltersGeneral VTK::CommonTransforms
  VTK::CommonExecutionModel VTK::CommonDataModel VTK::IOPLY)
target_include_directories(TestBVHReader PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(TestBVHReader PRIVATE ISOMETRICMORPH_DATA_DIR="${ISOMETRICMORPH_DATA_DIR}")
vtk_module_autoinit(TARGETS TestBVHReader MODULES VTK::IOXML)
add_test(NAME Filter.TestBVHReader COMMAND TestBVHReader "${ISOMETRICMORPH_BVH_FILE}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")

# The filter fuzzer: random poses, hazards and settings through the pipeline.
add_executable(FuzzFilter FuzzFilter.cxx)
target_link_libraries(FuzzFilter PRIVATE
  IsometricMorph::IsometricMorphFilters IsometricMorphCore VTK::IOPLY VTK::IOXML VTK::CommonTransforms VTK::FiltersGeneral
  VTK::CommonExecutionModel VTK::CommonDataModel)
target_include_directories(FuzzFilter PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(FuzzFilter PRIVATE ISOMETRICMORPH_DATA_DIR="${ISOMETRICMORPH_DATA_DIR}")
vtk_module_autoinit(TARGETS FuzzFilter MODULES VTK::IOPLY)
isometricmorph_add_checked_test(NAME Filter.FuzzFilter EXPECT "defects refused naming the defect, 0 failures"
  COMMAND "$<TARGET_FILE:FuzzFilter>" 2000 1)

# The C++ example program, run on the bundled horse.
isometricmorph_add_checked_test(NAME Example.MorphPLY EXPECT "wrote 5 frames"
  COMMAND "$<TARGET_FILE:MorphPLY>" "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-0001.ply"
          "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-0020.ply"
          "${CMAKE_CURRENT_BINARY_DIR}/MorphPLY/horse" 5)

# Install the project into the build tree, then configure and build an
# outside CMake project against that install and run it.
set(install_proof "outside project morphed 8431 points")
if (TARGET ParaView::pvpython)
  string(APPEND install_proof ".*from the prefix: True, finds the installed plugin: True"
    ".*installed plugin morphed 1515 points")
endif ()
isometricmorph_add_checked_test(NAME Install.OutsideProject EXPECT "${install_proof}"
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Install
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/Install
    -DVTK_DIR=${VTK_DIR}
    "-DGENERATOR=${CMAKE_GENERATOR}" "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    "-DPVPYTHON=$<$<TARGET_EXISTS:ParaView::pvpython>:$<TARGET_FILE:ParaView::pvpython>>"
    -DDATA_DIR=${ISOMETRICMORPH_DATA_DIR}
    "-DPLUGIN_SUBDIR=${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/IsometricMorph"
    "-DPYTHON_SUBDIR=${PARAVIEW_PYTHONPATH}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/RunInstallTest.cmake")
set_tests_properties(Install.OutsideProject PROPERTIES RESOURCE_LOCK build-install)
