# The real ParaView GUI under Xvfb: the XML event script is played by
# ParaView's test utility (Qt testing), which compares the render view with
# the baseline at the end.
find_program(PARAVIEW_EXECUTABLE paraview REQUIRED)
configure_file(TestGUIMorph.xml.in "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph.xml" @ONLY)
get_filename_component(isometricmorph_plugin_dir "${ISOMETRICMORPH_PLUGIN_PATH}" DIRECTORY)
add_test(NAME GUI.TestGUIMorph
  COMMAND "${PARAVIEW_EXECUTABLE}" --dr
    "--plugin-search-paths=${isometricmorph_plugin_dir}" --plugins=IsometricMorph
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph.xml"
    "--test-directory=${PROJECT_BINARY_DIR}/Testing/Temporary"
    "--test-baseline=${PROJECT_SOURCE_DIR}/Testing/Baselines/TestGUIMorph.png"
    --test-threshold=0.05 --exit)
# The GUI and the pvpython image test each open a window: keep them apart.
set_tests_properties(GUI.TestGUIMorph PROPERTIES LABELS image RUN_SERIAL ON TIMEOUT 300)
