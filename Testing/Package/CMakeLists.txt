# The Debian package: cpack makes it from this build, and its file list and
# dependencies are what users install (Testing/Package/CheckDebianPackage.py).
# It packs what the build installs, so it runs after the build is complete.
# Every test of this directory gets an MPI session base of its own
# (CMake/IsometricMorphTesting.cmake).
isometricmorph_isolate_mpi_sessions_at_end()
find_program(DPKG_DEB_EXECUTABLE dpkg-deb)
find_program(DPKG_SHLIBDEPS_EXECUTABLE dpkg-shlibdeps)
find_program(FILE_EXECUTABLE file)
if (NOT DPKG_DEB_EXECUTABLE OR NOT DPKG_SHLIBDEPS_EXECUTABLE OR NOT FILE_EXECUTABLE)
  isometricmorph_add_skipped_test(Package.DebianPackage
    "dpkg-deb, dpkg-shlibdeps (Debian's dpkg-dev) or file is missing, so no .deb can be made here")
  return ()
endif ()
get_filename_component(cmake_bin "${CMAKE_COMMAND}" DIRECTORY)
find_program(CPACK_EXECUTABLE cpack HINTS "${cmake_bin}" NO_DEFAULT_PATH)
isometricmorph_add_checked_test(NAME Package.DebianPackage EXPECT "package isometricmorph_.*\\.deb: [0-9]+ files, Depends: "
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/CheckDebianPackage.py" "${CPACK_EXECUTABLE}"
          "${PROJECT_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/deb" "${PROJECT_VERSION}" "${ParaView_VERSION}")
# cpack installs the build tree into its staging folder as the install test
# does into its prefix; both write the build's install_manifest.txt.
set_tests_properties(Package.DebianPackage PROPERTIES RESOURCE_LOCK build-install)
