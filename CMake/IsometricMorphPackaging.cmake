# The Debian package, made from the build tree by `cpack -G DEB` (in
# build/package/): the plugin, the VTK module's library, headers and CMake
# package, and the Python package, installed under /usr (the plugin in
# lib/paraview-5.11/plugins, loaded by path: Debian's ParaView reads no
# plugin list a package could add to), for the Debian ParaView they were
# built against. Its dependencies: that ParaView release
# (its libraries and its Python), numpy, and whatever dpkg-shlibdeps finds
# the binaries link (CHOLMOD and the C++ runtime); it recommends OpenBLAS.
set(isometricmorph_paraview_release "${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")
math(EXPR isometricmorph_paraview_next "${ParaView_VERSION_MINOR} + 1")
set(isometricmorph_paraview_range
  "(>= ${ParaView_VERSION}), PACKAGE (<< ${ParaView_VERSION_MAJOR}.${isometricmorph_paraview_next}~)")
set(isometricmorph_depends)
foreach (package IN ITEMS paraview python3-paraview)
  string(REPLACE "PACKAGE" "${package}" range "${isometricmorph_paraview_range}")
  list(APPEND isometricmorph_depends "${package} ${range}")
endforeach ()
list(APPEND isometricmorph_depends python3-numpy) # the Python package's array helper
string(REPLACE ";" ", " isometricmorph_depends "${isometricmorph_depends}")

# Debian wants the licence as share/doc/<package>/copyright.
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/isometricmorph" RENAME copyright)
install(FILES README.md CITATION.cff DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/isometricmorph")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME isometricmorph)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "The IsometricMorph developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "ParaView plugin: morph poses of a triangle mesh or skeleton as isometrically as possible")
set(CPACK_PACKAGE_DESCRIPTION
  "IsometricMorph morphs between poses of one triangle mesh or skeleton keeping edge lengths as far as possible (Wuhrer, Bose, Shu, O'Rourke and Brunton's shape space, refined), plays keyframe series with isometric in-betweens, and reads BVH motion capture. It provides the ParaView ${isometricmorph_paraview_release} plugin, the VTK module with its headers and CMake package, and the Python package isometricmorph.")
set(CPACK_PACKAGE_DIRECTORY "${PROJECT_BINARY_DIR}/package")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The IsometricMorph developers")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${isometricmorph_depends}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview-dev")
# CHOLMOD runs on any BLAS; with Debian's fallback, the reference BLAS, the
# factorisation in every set-up is 1.7 times slower (338k triangles).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libopenblas0")
include(CPack)
