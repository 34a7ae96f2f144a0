# The real ParaView GUI under Xvfb: the XML event script is played by
# ParaView's test utility (Qt testing), which compares the render view with
# the baseline at the end.
if (NOT TARGET ParaView::paraview)
  foreach (test IN ITEMS GUI.TestGUIMorph GUI.mismatch-is-caught)
    isometricmorph_add_skipped_test(${test} "this ParaView has no GUI (paraview) to test")
  endforeach ()
  return ()
endif ()
set(PARAVIEW_EXECUTABLE "$<TARGET_FILE:ParaView::paraview>")
set(isometricmorph_plugin_dir "$<TARGET_FILE_DIR:IsometricMorph>")

# The event script, stepping the animation `steps` frames with the VCR toolbar.
function(isometricmorph_gui_script file steps)
  set(GUI_STEPS ${steps})
  string(REPEAT
    "  <pqevent object=\"pqClientMainWindow/VCRToolbar/actionVCRNextFrame\" command=\"activate\" arguments=\"\" />\n"
    ${steps} GUI_NEXT_FRAME_EVENTS)
  configure_file(TestGUIMorph.xml.in "${file}" @ONLY)
endfunction()

function(isometricmorph_gui_command var script directory)
  set(${var}
    "${PARAVIEW_EXECUTABLE}" --dr
    "--plugin-search-paths=${isometricmorph_plugin_dir}" --plugins=IsometricMorph
    "--test-script=${script}"
    "--test-directory=${directory}"
    "--test-baseline=${PROJECT_SOURCE_DIR}/Testing/Baselines/TestGUIMorph.png"
    --test-threshold=0.05 --exit PARENT_SCOPE)
endfunction()

isometricmorph_gui_script("${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph.xml" 10)
isometricmorph_gui_command(gui "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary")
add_test(NAME GUI.TestGUIMorph COMMAND ${gui})

# The comparison can fail: the same session stopped at 5 of the 20 steps
# (t = 0.25) must be reported as a mismatch with the t = 0.5 baseline, by the
# image comparison itself (not a crash or a missing file).
isometricmorph_gui_script("${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph-t0.25.xml" 5)
isometricmorph_gui_command(gui_mismatch "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph-t0.25.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary/mismatch")
isometricmorph_add_checked_test(NAME GUI.mismatch-is-caught EXPECT_FAILURE
  EXPECT "Failed Image Test"
  COMMAND ${gui_mismatch})

# The GUI and the pvpython image test each open a window: keep them apart.
set_tests_properties(GUI.TestGUIMorph GUI.mismatch-is-caught PROPERTIES
  LABELS image RUN_SERIAL ON TIMEOUT 300)
