# pvpython tests of the plugin.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
add_test(NAME Python.TestPluginTime
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginTime.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}")
