# The VTK-free core: plain C++17 on Eigen and the Boost Graph Library. An
# object library, so the VTK module embeds it and the core tests link it
# without VTK.
add_library(IsometricMorphCore OBJECT
  CandidateSet.cxx
  DeformationGradient.cxx
  DualTree.cxx
  IsometricMorphCore.cxx
  LeastSquaresReconstruction.cxx
  MeshTopology.cxx
  MorphMetrics.cxx
  PaperReconstruction.cxx
  RigidAlignment.cxx
  ShapeSpaceEncoding.cxx
  SkeletonShapeSpace.cxx
  Slerp.cxx
  TreePlacement.cxx)
target_include_directories(IsometricMorphCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(IsometricMorphCore PUBLIC Eigen3::Eigen Boost::headers)
target_compile_features(IsometricMorphCore PUBLIC cxx_std_17)
set_target_properties(IsometricMorphCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
