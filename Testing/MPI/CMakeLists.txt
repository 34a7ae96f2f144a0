# The filters under MPI (pvbatch on 2 and 3 ranks), each run compared with
# the serial output the same tests save first.
# Every test of this directory gets an MPI session base of its own
# (CMake/IsometricMorphTesting.cmake).
isometricmorph_isolate_mpi_sessions_at_end()
set(mpi_tests MPI.SerialReference MPI.EmptyPieces2 MPI.EmptyPieces3 MPI.SplitPoses
  MPI.FramesInParallel2 MPI.FramesInParallel3 MPI.FramesInParallelMatch2 MPI.FramesInParallelMatch3
  MPI.RedistributedReference MPI.Redistributed2 MPI.Redistributed3)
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
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${reference}" "${ISOMETRICMORPH_DATA_DIR}")
set_tests_properties(MPI.SplitPoses PROPERTIES FIXTURES_REQUIRED mpi_reference RUN_SERIAL ON TIMEOUT 180)

# Frames in parallel (Examples/frames_in_parallel.py): each rank computes its
# own contiguous share of the 9 time steps, one thread each, and sets up only
# the segments its share touches: 2 in all on 2 ranks, 4 on 3 (the middle
# share straddles the middle keyframe); shares of every other frame would need
# 4 on 2 ranks. The frames written equal the serial output.
set(setups_on_2 2)
set(setups_on_3 4)
foreach (ranks IN ITEMS 2 3)
  set(frames "${CMAKE_CURRENT_BINARY_DIR}/frames${ranks}")
  # No frame of an earlier run may stand in for one this run failed to write.
  add_test(NAME MPI.FramesInParallelClean${ranks} COMMAND "${CMAKE_COMMAND}" -E rm -rf "${frames}")
  set_tests_properties(MPI.FramesInParallelClean${ranks} PROPERTIES FIXTURES_SETUP clean_frames${ranks})
  isometricmorph_add_checked_test(NAME MPI.FramesInParallel${ranks}
    EXPECT "wrote 9 frames on ${ranks} ranks [(]${setups_on_${ranks}} segment setups in all[)]"
    REJECT "ERR[|]"
    COMMAND "${ISOMETRICMORPH_MPIEXEC}" --allow-run-as-root --oversubscribe -n ${ranks}
            "$<TARGET_FILE:ParaView::pvbatch>" --symmetric "${CMAKE_SOURCE_DIR}/Examples/frames_in_parallel.py"
            "${ISOMETRICMORPH_PLUGIN_PATH}" "${frames}" --resample 4
            "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-0001.ply" "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-0010.ply"
            "${ISOMETRICMORPH_DATA_DIR}/horse-gallop-0020.ply")
  set_tests_properties(MPI.FramesInParallel${ranks} PROPERTIES FIXTURES_SETUP parallel_frames${ranks}
    FIXTURES_REQUIRED clean_frames${ranks}
    ENVIRONMENT "VTK_SMP_MAX_THREADS=1;OMP_NUM_THREADS=1" RUN_SERIAL ON TIMEOUT 180)
  isometricmorph_add_checked_test(NAME MPI.FramesInParallelMatch${ranks}
    EXPECT "9 frames written in parallel match the serial output"
    COMMAND "$<TARGET_FILE:ParaView::pvpython>" "${CMAKE_CURRENT_SOURCE_DIR}/CompareFrames.py" "${frames}" "${reference}")
  set_tests_properties(MPI.FramesInParallelMatch${ranks} PROPERTIES
    FIXTURES_REQUIRED "mpi_reference;parallel_frames${ranks}")
endforeach ()

# Poses spread by RedistributeDataSet, on 2 and 3 ranks, against the same
# pipeline run serially. Where expat defers reparsing (Debian 12's, since its
# fix of CVE-2023-52425), RedistributeDataSet fails by itself unless every
# rank preloads ExpatNoDeferral.
find_package(EXPAT)
set(preload)
if (EXPAT_FOUND)
  include(CheckSymbolExists)
  set(CMAKE_REQUIRED_INCLUDES "${EXPAT_INCLUDE_DIRS}")
  set(CMAKE_REQUIRED_LIBRARIES "${EXPAT_LIBRARIES}")
  check_symbol_exists(XML_SetReparseDeferralEnabled "expat.h" ISOMETRICMORPH_EXPAT_DEFERS)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_LIBRARIES)
  if (ISOMETRICMORPH_EXPAT_DEFERS)
    add_library(ExpatNoDeferral MODULE ExpatNoDeferral.c)
    target_link_libraries(ExpatNoDeferral PRIVATE EXPAT::EXPAT ${CMAKE_DL_LIBS})
    set(preload "LD_PRELOAD=$<TARGET_FILE:ExpatNoDeferral>")
  endif ()
endif ()
if (NOT EXPAT_FOUND)
  foreach (test IN ITEMS MPI.RedistributedReference MPI.Redistributed2 MPI.Redistributed3)
    isometricmorph_add_skipped_test(${test} "expat's headers (libexpat1-dev) are missing")
  endforeach ()
  return ()
endif ()
set(redistributed "${CMAKE_CURRENT_BINARY_DIR}/redistributed")
isometricmorph_add_checked_test(NAME MPI.RedistributedReference EXPECT "saved 11 serial frames of redistributed poses"
  REJECT "ERR[|]"
  COMMAND "${CMAKE_COMMAND}" -E env ${preload} "$<TARGET_FILE:ParaView::pvbatch>"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestRedistributed.py"
          "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}" "${redistributed}" serial)
set_tests_properties(MPI.RedistributedReference PROPERTIES FIXTURES_SETUP redistributed_reference)
foreach (ranks IN ITEMS 2 3)
  isometricmorph_add_checked_test(NAME MPI.Redistributed${ranks}
    EXPECT "poses spread by RedistributeDataSet over ${ranks} ranks: 11 frames match the serial output"
    REJECT "ERR[|]"
    COMMAND "${ISOMETRICMORPH_MPIEXEC}" --allow-run-as-root --oversubscribe -n ${ranks}
            $<$<BOOL:${preload}>:-x> ${preload}
            "$<TARGET_FILE:ParaView::pvbatch>" "${CMAKE_CURRENT_SOURCE_DIR}/TestRedistributed.py"
            "${ISOMETRICMORPH_PLUGIN_PATH}" "${ISOMETRICMORPH_DATA_DIR}" "${redistributed}" compare)
  set_tests_properties(MPI.Redistributed${ranks} PROPERTIES FIXTURES_REQUIRED redistributed_reference
    RUN_SERIAL ON TIMEOUT 300)
endforeach ()
