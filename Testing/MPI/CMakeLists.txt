# The filters under MPI (pvbatch on 2 and 3 ranks), each run compared with
# the serial output the same tests save first.
set(mpi_tests MPI.SerialReference MPI.EmptyPieces2 MPI.EmptyPieces3 MPI.SplitPoses)
find_program(ISOMETRICMORPH_MPIEXEC NAMES mpiexec mpirun)
if (NOT TARGET ParaView::pvbatch OR NOT TARGET ParaView::pvpython OR NOT ISOMETRICMORPH_MPIEXEC)
  foreach (test IN LISTS mpi_tests)
    isometricmorph_add_skipped_test(${test} "this ParaView has no pvbatch and pvpython, or there is no mpiexec")
  endforeach ()
  return ()
endif ()
set(reference "${CMAKE_CURRENT_BINARY_DIR}/serial")
isometricmorph_add_checked_test(NAME MPI.SerialReference EXPECT "saved [0-9]+ serial frames"
  COMMAND "$<TARGET_FILE:ParaView::pvpython>" "${CMAKE_CURRENT_SOURCE_DIR}/TestEmptyPieces.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}" "${reference}" serial)
set_tests_properties(MPI.SerialReference PROPERTIES FIXTURES_SETUP mpi_reference)
# Serial readers: rank 0 holds everything, the others empty pieces. No rank
# may print an error (the exit code does not show other ranks' errors).
foreach (ranks IN ITEMS 2 3)
  isometricmorph_add_checked_test(NAME MPI.EmptyPieces${ranks} EXPECT "[0-9]+ frames match the serial output"
    REJECT "ERR[|]"
    COMMAND "${ISOMETRICMORPH_MPIEXEC}" --allow-run-as-root --oversubscribe -n ${ranks}
            "$<TARGET_FILE:ParaView::pvbatch>" "${CMAKE_CURRENT_SOURCE_DIR}/TestEmptyPieces.py"
            "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}" "${reference}" compare)
  set_tests_properties(MPI.EmptyPieces${ranks} PROPERTIES FIXTURES_REQUIRED mpi_reference RUN_SERIAL ON TIMEOUT 300)
endforeach ()

# Poses split over the ranks (partitioned .pvtp): without global ids refused
# on every rank (no rank left waiting: the timeout); with them gathered and
# equal to the serial output.
isometricmorph_add_checked_test(NAME MPI.SplitPoses
  EXPECT "without GlobalPointIds.*split poses without global ids refused; with them [0-9]+ frames match the serial output"
  COMMAND "${ISOMETRICMORPH_MPIEXEC}" --allow-run-as-root --oversubscribe -n 2
          "$<TARGET_FILE:ParaView::pvbatch>" "${CMAKE_CURRENT_SOURCE_DIR}/TestSplitPoses.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${reference}")
set_tests_properties(MPI.SplitPoses PROPERTIES FIXTURES_REQUIRED mpi_reference RUN_SERIAL ON TIMEOUT 180)
