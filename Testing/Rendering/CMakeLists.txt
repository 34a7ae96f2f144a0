# Regression images: each scene rendered with a fixed camera and compared
# with its baseline in Testing/Baselines. Run under xvfb-run (Mesa llvmpipe).
# Every test of this directory gets an MPI session base of its own
# (CMake/IsometricMorphTesting.cmake).
isometricmorph_isolate_mpi_sessions_at_end()
set(ISOMETRICMORPH_BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
set(image_output_dir "${PROJECT_BINARY_DIR}/Testing/Temporary")

add_executable(TestMorphImage TestMorphImage.cxx)
target_link_libraries(TestMorphImage PRIVATE
  IsometricMorph::IsometricMorphFilters IsometricMorphCore
  VTK::IOPLY VTK::IOXML VTK::FiltersCore VTK::FiltersGeneral VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::TestingRendering)
target_include_directories(TestMorphImage PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
vtk_module_autoinit(TARGETS TestMorphImage
  MODULES VTK::IOPLY VTK::IOXML VTK::RenderingOpenGL2 VTK::InteractionStyle)

foreach (scene IN ITEMS polygon-t0 polygon-t0.5 polygon-t1 horse-t0.5 skeleton-t0.5)
  add_test(NAME Image.${scene}
    COMMAND TestMorphImage ${scene} -D "${ISOMETRICMORPH_DATA_DIR}"
      -V "${ISOMETRICMORPH_BASELINE_DIR}/TestMorphImage-${scene}.png" -T "${image_output_dir}")
  set_tests_properties(Image.${scene} PROPERTIES LABELS image)
endforeach ()

# The comparison can fail: t = 0.5 against the t = 0 baseline is a mismatch.
add_test(NAME Image.mismatch-is-caught
  COMMAND TestMorphImage polygon-t0.5 --expect-mismatch -D "${ISOMETRICMORPH_DATA_DIR}"
    -V "${ISOMETRICMORPH_BASELINE_DIR}/TestMorphImage-polygon-t0.png" -T "${image_output_dir}/mismatch")
set_tests_properties(Image.mismatch-is-caught PROPERTIES LABELS image)

# A regression of the default method's quality shows: the horse with every
# deviation doubled no longer matches its baseline.
add_test(NAME Image.doubled-deviation-is-caught
  COMMAND TestMorphImage horse-t0.5 --deviation-scale 2 --expect-mismatch -D "${ISOMETRICMORPH_DATA_DIR}"
    -V "${ISOMETRICMORPH_BASELINE_DIR}/TestMorphImage-horse-t0.5.png" -T "${image_output_dir}/doubled")
set_tests_properties(Image.doubled-deviation-is-caught PROPERTIES LABELS image)
