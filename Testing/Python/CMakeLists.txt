# pvpython tests of the plugin.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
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
set_tests_properties(Python.TestPluginImage PROPERTIES LABELS image)

# The demo's renderers (./run.sh demo), so the demo cannot silently break.
foreach (demo IN ITEMS demo_render demo_skeleton)
  add_test(NAME Demo.${demo}
    COMMAND "${PVPYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/${demo}.py"
            "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Demo.${demo} PROPERTIES PASS_REGULAR_EXPRESSION "rendered 5 frames|skeleton_strip.png")
endforeach ()
