# The sanitizer build: the VTK-free core, its tests and the fuzzer, with
# AddressSanitizer and UndefinedBehaviorSanitizer, without VTK or ParaView.
# Configured by `./run.sh sanitize` as its own project:
#   cmake -S Testing/Fuzz -B build-sanitize && cmake --build build-sanitize && ctest
cmake_minimum_required(VERSION 3.16)
project(IsometricMorphSanitize CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED)
enable_testing()
set(root "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-O1 -g ${sanitize})
add_link_options(${sanitize})
# The core exactly as the product builds it, but without CHOLMOD (its BLAS
# is not instrumented): Eigen's SimplicialLDLT is the other supported solver.
set(ISOMETRICMORPH_USE_CHOLMOD OFF CACHE BOOL "" FORCE)
add_subdirectory("${root}/Filters/Core" core)
add_subdirectory("${root}/Metrics" metrics)

include("${root}/CMake/IsometricMorphTesting.cmake")

add_executable(FuzzCore FuzzCore.cxx)
target_link_libraries(FuzzCore PRIVATE IsometricMorphCore)
target_include_directories(FuzzCore PRIVATE "${root}/Testing/Core")
isometricmorph_add_checked_test(NAME Sanitize.FuzzCore EXPECT "defects refused naming the defect, 0 failures"
  COMMAND "$<TARGET_FILE:FuzzCore>" 4000 1)

add_executable(FuzzBVH FuzzBVH.cxx)
target_link_libraries(FuzzBVH PRIVATE IsometricMorphCore)
target_include_directories(FuzzBVH PRIVATE "${root}/Testing/Core")
isometricmorph_add_checked_test(NAME Sanitize.FuzzBVH EXPECT "refused naming the defect and its line, .*, 0 failures"
  COMMAND "$<TARGET_FILE:FuzzBVH>" 5000 1)

set(sanitized_tests ${ISOMETRICMORPH_CORE_TESTS})
list(REMOVE_ITEM sanitized_tests TestRealDataQuality TestContinuity TestNormalPull) # minutes under the sanitizers; the main build runs them
foreach (test IN LISTS sanitized_tests)
  isometricmorph_add_core_test(Sanitize ${test})
endforeach ()

# The CHOLMOD build's own back-substitution, instrumented on its own: it
# reads CHOLMOD's factor arrays directly, so out-of-range reads there are
# what this run looks for (CHOLMOD itself is not instrumented).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if (CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  add_executable(TestSupernodalSolve "${root}/Testing/Core/TestSupernodalSolve.cxx"
    "${root}/Filters/Core/SupernodalSolve.cxx" "${root}/Filters/Core/MeshTopology.cxx")
  target_include_directories(TestSupernodalSolve PRIVATE "${root}/Filters/Core" "${root}/Testing/Core" "${root}/Metrics"
    "${CHOLMOD_INCLUDE_DIR}")
  target_link_libraries(TestSupernodalSolve PRIVATE Eigen3::Eigen Boost::headers "${CHOLMOD_LIBRARY}")
  target_compile_definitions(TestSupernodalSolve PRIVATE ISOMETRICMORPH_DATA_DIR="${root}/Data")
  add_test(NAME Sanitize.TestSupernodalSolve COMMAND TestSupernodalSolve)
else ()
  isometricmorph_add_skipped_test(Sanitize.TestSupernodalSolve
    "CHOLMOD was not found (libsuitesparse-dev): no supernodal back-substitution to instrument")
endif ()
