# A user's own project: find the installed IsometricMorph and link it.
cmake_minimum_required(VERSION 3.16)
project(MorphUser CXX)
find_package(IsometricMorph REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOPLY)
add_executable(MorphUser MorphUser.cxx)
target_link_libraries(MorphUser PRIVATE IsometricMorph::IsometricMorphFilters VTK::IOPLY)
vtk_module_autoinit(TARGETS MorphUser MODULES VTK::IOPLY)
