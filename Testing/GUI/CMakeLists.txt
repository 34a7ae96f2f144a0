# The real ParaView GUI under Xvfb: the XML event script is played by
# ParaView's test utility (Qt testing), which compares the render view with
# the baseline at the end.
if (NOT TARGET ParaView::paraview)
  foreach (test IN ITEMS GUI.TestGUIMorph GUI.mismatch-is-caught GUI.TestGUISequence GUI.sequence-mismatch-is-caught
    GUI.TestGUIMocap GUI.mocap-mismatch-is-caught)
    isometricmorph_add_skipped_test(${test} "this ParaView has no GUI (paraview) to test")
  endforeach ()
  return ()
endif ()
set(PARAVIEW_EXECUTABLE "$<TARGET_FILE:ParaView::paraview>")
set(isometricmorph_plugin_dir "$<TARGET_FILE_DIR:IsometricMorph>")

# The event script from `template`, stepping the animation `steps` frames
# with the VCR toolbar.
function(isometricmorph_gui_script template file steps)
  set(GUI_STEPS ${steps})
  # The bundled PLY keyframes as one file series (the file dialog groups
  # horse-gallop-0001.ply ... -0040.ply as horse-gallop-..ply).
  set(GUI_KEYFRAMES "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-..ply")
  string(REPEAT
    "  <pqevent object=\"pqClientMainWindow/VCRToolbar/actionVCRNextFrame\" command=\"activate\" arguments=\"\" />\n"
    ${steps} GUI_NEXT_FRAME_EVENTS)
  configure_file(${template} "${file}" @ONLY)
endfunction()

function(isometricmorph_gui_command var script directory baseline)
  set(${var}
    "${PARAVIEW_EXECUTABLE}" --dr
    "--plugin-search-paths=${isometricmorph_plugin_dir}" --plugins=IsometricMorph
    "--test-script=${script}"
    "--test-directory=${directory}"
    "--test-baseline=${PROJECT_SOURCE_DIR}/Testing/Baselines/${baseline}"
    --test-threshold=0.05 --exit PARENT_SCOPE)
endfunction()

isometricmorph_gui_script(TestGUIMorph.xml.in "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph.xml" 10)
isometricmorph_gui_command(gui "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary" TestGUIMorph.png)
add_test(NAME GUI.TestGUIMorph COMMAND ${gui})

# The comparison can fail: the same session stopped at 5 of the 20 steps
# (t = 0.25) must be reported as a mismatch with the t = 0.5 baseline, by the
# image comparison itself (not a crash or a missing file).
isometricmorph_gui_script(TestGUIMorph.xml.in "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph-t0.25.xml" 5)
isometricmorph_gui_command(gui_mismatch "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMorph-t0.25.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary/mismatch" TestGUIMorph.png)
isometricmorph_add_checked_test(NAME GUI.mismatch-is-caught EXPECT_FAILURE
  EXPECT "Failed Image Test"
  COMMAND ${gui_mismatch})

# A keyframe series played through the VCR toolbar.
isometricmorph_gui_script(TestGUISequence.xml.in "${CMAKE_CURRENT_BINARY_DIR}/TestGUISequence.xml" 15)
isometricmorph_gui_command(gui_sequence "${CMAKE_CURRENT_BINARY_DIR}/TestGUISequence.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary" TestGUISequence.png)
add_test(NAME GUI.TestGUISequence COMMAND ${gui_sequence})
# Stopped at 10 steps (keyframe 1, at time 1) it must not match the
# in-between's baseline.
isometricmorph_gui_script(TestGUISequence.xml.in "${CMAKE_CURRENT_BINARY_DIR}/TestGUISequence-t1.xml" 10)
isometricmorph_gui_command(gui_sequence_mismatch "${CMAKE_CURRENT_BINARY_DIR}/TestGUISequence-t1.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary/mismatch" TestGUISequence.png)
isometricmorph_add_checked_test(NAME GUI.sequence-mismatch-is-caught EXPECT_FAILURE
  EXPECT "Failed Image Test"
  COMMAND ${gui_sequence_mismatch})

# A motion-capture clip opened through File > Open and played 120 frames.
isometricmorph_gui_script(TestGUIMocap.xml.in "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMocap.xml" 120)
isometricmorph_gui_command(gui_mocap "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMocap.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary" TestGUIMocap.png)
add_test(NAME GUI.TestGUIMocap COMMAND ${gui_mocap})
# Stopped at frame 60 it must not match frame 120's baseline.
isometricmorph_gui_script(TestGUIMocap.xml.in "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMocap-60.xml" 60)
isometricmorph_gui_command(gui_mocap_mismatch "${CMAKE_CURRENT_BINARY_DIR}/TestGUIMocap-60.xml"
  "${PROJECT_BINARY_DIR}/Testing/Temporary/mismatch" TestGUIMocap.png)
isometricmorph_add_checked_test(NAME GUI.mocap-mismatch-is-caught EXPECT_FAILURE
  EXPECT "Failed Image Test"
  COMMAND ${gui_mocap_mismatch})

# The GUI and the pvpython image test each open a window: keep them apart.
set_tests_properties(GUI.TestGUIMorph GUI.mismatch-is-caught GUI.TestGUISequence GUI.sequence-mismatch-is-caught
  GUI.TestGUIMocap GUI.mocap-mismatch-is-caught PROPERTIES
  LABELS image RUN_SERIAL ON TIMEOUT 300)
