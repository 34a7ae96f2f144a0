# The real ParaView GUI under Xvfb: the XML event script is played by
# ParaView's test utility (Qt testing), which compares the render view with
# the baseline at the end.
# Every test of this directory gets an MPI session base of its own
# (CMake/IsometricMorphTesting.cmake).
isometricmorph_isolate_mpi_sessions_at_end()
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

# GUI.<name>: the session of `template` stepped `steps` frames, compared
# with the baseline. GUI.<mismatch>: the same session stopped after `wrong`
# steps must be reported as a mismatch with that baseline, by the image
# comparison itself (not a crash or a missing file). The GUI and the
# pvpython image tests each open a window: they run alone.
function(isometricmorph_gui_test name template steps baseline mismatch wrong)
  set(base "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  isometricmorph_gui_script(${template} "${base}.xml" ${steps})
  isometricmorph_gui_command(right "${base}.xml" "${PROJECT_BINARY_DIR}/Testing/Temporary" ${baseline})
  add_test(NAME GUI.${name} COMMAND ${right})
  isometricmorph_gui_script(${template} "${base}-${wrong}.xml" ${wrong})
  isometricmorph_gui_command(stopped "${base}-${wrong}.xml" "${PROJECT_BINARY_DIR}/Testing/Temporary/mismatch"
    ${baseline})
  isometricmorph_add_checked_test(NAME GUI.${mismatch} EXPECT_FAILURE EXPECT "Failed Image Test" COMMAND ${stopped})
  set_tests_properties(GUI.${name} GUI.${mismatch} PROPERTIES LABELS image RUN_SERIAL ON TIMEOUT 300)
endfunction()

# The two-input filter: 10 of 20 steps reach t = 0.5; stopped at 5 (t = 0.25).
isometricmorph_gui_test(TestGUIMorph TestGUIMorph.xml.in 10 TestGUIMorph.png mismatch-is-caught 5)
# A keyframe series played through the VCR toolbar to time 1.5; stopped at
# 10 steps (keyframe 1, at time 1).
isometricmorph_gui_test(TestGUISequence TestGUISequence.xml.in 15 TestGUISequence.png sequence-mismatch-is-caught 10)
# A motion-capture clip opened through File > Open and played 120 frames;
# stopped at frame 60.
isometricmorph_gui_test(TestGUIMocap TestGUIMocap.xml.in 120 TestGUIMocap.png mocap-mismatch-is-caught 60)
