# pvpython tests of the plugin, where this ParaView has pvpython.
# Every test of this directory gets an MPI session base of its own
# (CMake/IsometricMorphTesting.cmake).
isometricmorph_isolate_mpi_sessions_at_end()
set(python_tests Python.TestPluginTime Python.TestPluginImage Python.mismatch-is-caught Python.TestTemporalSeries
  Python.TestPythonWrapping
  Python.TestBVHResample Demo.demo_mocap
  Demo.demo_render
  Demo.demo_skeleton Demo.demo_sequence Example.MorphSequence)
if (NOT TARGET ParaView::pvpython)
  foreach (test IN LISTS python_tests)
    isometricmorph_add_skipped_test(${test} "this ParaView has no pvpython (built without Python)")
  endforeach ()
  return ()
endif ()
set(PVPYTHON_EXECUTABLE "$<TARGET_FILE:ParaView::pvpython>")
add_test(NAME Python.TestPluginTime
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginTime.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}")

# The plugin rendered in pvpython against a baseline image.
set(python_image_dir "${PROJECT_BINARY_DIR}/Testing/Temporary")
add_test(NAME Python.TestPluginImage
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginImage.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" -D "${ISOMETRICMORPH_DATA_DIR}"
          -V "${PROJECT_SOURCE_DIR}/Testing/Baselines/TestPluginImage.png"
          -T "${python_image_dir}" --threshold 0.05)
# The comparison can fail: the same rendering against the C++ horse baseline
# (same camera and size, another colour map) is reported as a mismatch by the
# image comparison itself, not by a missing file or a crash.
isometricmorph_add_checked_test(NAME Python.mismatch-is-caught EXPECT_FAILURE
  EXPECT "Failed Image Test \\( TestMorphImage-horse-t0.5.png \\)"
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginImage.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" -D "${ISOMETRICMORPH_DATA_DIR}"
          -V "${PROJECT_SOURCE_DIR}/Testing/Baselines/TestMorphImage-horse-t0.5.png"
          -T "${python_image_dir}/mismatch" --threshold 0.05)
set_tests_properties(Python.TestPluginImage Python.mismatch-is-caught PROPERTIES LABELS image)

# The temporal interpolator on a PLY file series, 41 steps played, and its
# rendering at time 1.5.
isometricmorph_add_checked_test(NAME Python.TestTemporalSeries
  EXPECT "41 steps played, keyframes exact, image matches its baseline"
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTemporalSeries.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" -D "${ISOMETRICMORPH_DATA_DIR}"
          -V "${PROJECT_SOURCE_DIR}/Testing/Baselines/TestTemporalSeries.png"
          -T "${python_image_dir}" --threshold 0.05)
# It renders while fetching 41 steps, the longest GL session of the tests: run it alone.
set_tests_properties(Python.TestTemporalSeries PROPERTIES LABELS image RUN_SERIAL ON)

# A motion-capture clip opened by extension and resampled 4x: every bone
# exact over the 4253 steps, the linear blend's not.
isometricmorph_add_checked_test(NAME Python.TestBVHResample EXPECT "4253 resampled steps, every bone exact"
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBVHResample.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_BVH_FILE}")

# The demo's renderers (./run.sh demo), so the demo cannot silently break.
set(demo_render_done "rendered 5 frames into")
set(demo_skeleton_done "wrote skeleton.pvd \\([0-9]+ frames\\) and skeleton_strip.png")
set(demo_sequence_done "wrote keyframes.pvd \\(5 keyframes\\) and sequence_strip.png")
foreach (demo IN ITEMS demo_render demo_skeleton demo_sequence)
  isometricmorph_add_checked_test(NAME Demo.${demo} EXPECT "${${demo}_done}"
    COMMAND "${PVPYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/${demo}.py"
            "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
endforeach ()

# The motion-capture demo: the walk clip at 30 frames/s resampled 4x, bone
# lengths plotted for the morph and the linear blend.
isometricmorph_add_checked_test(NAME Demo.demo_mocap
  EXPECT "isometric [0-9.e-]+, linear blend .*wrote mocap_bones.png"
  COMMAND "${PVPYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/demo_mocap.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_BVH_FILE}" "${CMAKE_CURRENT_BINARY_DIR}")

# The C++ example resampling the sequence demo's keyframes: 4 segments, 41
# frames, one setup per segment.
isometricmorph_add_checked_test(NAME Example.MorphSequence EXPECT "wrote 41 frames \\(4 segment setups\\)"
  COMMAND "$<TARGET_FILE:MorphSequence>" "${CMAKE_CURRENT_BINARY_DIR}/keyframes.pvd"
          "${CMAKE_CURRENT_BINARY_DIR}/MorphSequence/horse" 10)
set_tests_properties(Demo.demo_sequence PROPERTIES FIXTURES_SETUP sequence_keyframes)
set_tests_properties(Example.MorphSequence PROPERTIES FIXTURES_REQUIRED sequence_keyframes)

# The module wrapped for Python, without LoadPlugin: the same points as the
# proxy, the numpy helper equal to the filter, the version.
isometricmorph_add_checked_test(NAME Python.TestPythonWrapping
  EXPECT "wrapped classes, numpy helper and plugin proxy agree bit for bit"
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonWrapping.py"
          "${ISOMETRICMORPH_DATA_DIR}" "${ISOMETRICMORPH_BVH_FILE}" "${PVPYTHON_EXECUTABLE}")
set_property(TEST Python.TestPythonWrapping APPEND PROPERTY ENVIRONMENT
  "PYTHONPATH=${ISOMETRICMORPH_PYTHONPATH}")
