# The VTK-free core: plain C++17 on Eigen and the Boost Graph Library. An
# object library, so the VTK module embeds it and the core tests link it
# without VTK.
add_library(IsometricMorphCore OBJECT
  AndersonAcceleration.cxx
  BVHMotion.cxx
  CandidateSet.cxx
  DeformationGradient.cxx
  DeformationGradientMethod.cxx
  BreadthFirstPatches.cxx
  DualTree.cxx
  IsometricMorphCore.cxx
  IsometricRefinement.cxx
  KeyframeSpline.cxx
  MiddleFrameStart.cxx
  MeshTopology.cxx
  MorphMethod.cxx
  PaperMethod.cxx
  PaperReconstruction.cxx
  PoseGeometry.cxx
  QuasiNewtonAcceleration.cxx
  RefinedMethod.cxx
  RigidAlignment.cxx
  ShapeSpaceEncoding.cxx
  ShapeSpaceMethod.cxx
  SkeletonMethod.cxx
  SkeletonShapeSpace.cxx
  Slerp.cxx
  SparseLeastSquares.cxx
  TreePlacement.cxx)
target_include_directories(IsometricMorphCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
find_package(Threads REQUIRED)
target_link_libraries(IsometricMorphCore PUBLIC Eigen3::Eigen Boost::headers Threads::Threads)
target_compile_features(IsometricMorphCore PUBLIC cxx_std_17)
set_target_properties(IsometricMorphCore PROPERTIES POSITION_INDEPENDENT_CODE ON)

# CHOLMOD (SuiteSparse) for the sparse Cholesky factorisation when present:
# factorised by CHOLMOD, back-substituted by SupernodalSolve.cxx (the
# benchmark report compares it with Eigen's SimplicialLDLT, the fallback).
option(ISOMETRICMORPH_USE_CHOLMOD "Use SuiteSparse CHOLMOD for the sparse factorisation" ON)
set(ISOMETRICMORPH_HAVE_CHOLMOD_BUILD OFF CACHE INTERNAL "")
if (ISOMETRICMORPH_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if (CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "IsometricMorph: using CHOLMOD (${CHOLMOD_LIBRARY})")
    target_compile_definitions(IsometricMorphCore PUBLIC ISOMETRICMORPH_HAVE_CHOLMOD)
    target_include_directories(IsometricMorphCore PUBLIC "${CHOLMOD_INCLUDE_DIR}")
    target_link_libraries(IsometricMorphCore PUBLIC "${CHOLMOD_LIBRARY}" ${CMAKE_DL_LIBS}) # dlsym: OpenBLAS's threads
    target_sources(IsometricMorphCore PRIVATE SupernodalSolve.cxx)
    set(ISOMETRICMORPH_HAVE_CHOLMOD_BUILD ON CACHE INTERNAL "")
  else ()
    message(STATUS "IsometricMorph: CHOLMOD not found, using Eigen's SimplicialLDLT")
  endif ()
endif ()
