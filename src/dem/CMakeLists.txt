# libdem: the in-tree DEM core of suspensionFoam. Pure C++17 + Eigen 3, no OpenFOAM.
cmake_minimum_required(VERSION 3.16)
project(libdem LANGUAGES CXX)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(dem STATIC
    Errors.cpp
    Box.cpp
    ParticleStore.cpp
    RigidGroup.cpp
    NeighbourList.cpp
    contact/SubModel.cpp
    contact/ContactLaw.cpp
    ForceLoop.cpp
    Integrator.cpp
    ImplicitDamping.cpp
    GaussSeidelCG.cpp
    Diagnostics.cpp
    System.cpp
    Checkpoint.cpp
)
target_include_directories(dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(dem PUBLIC Eigen3::Eigen)
target_compile_features(dem PUBLIC cxx_std_17)
set_target_properties(dem PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_EXTENSIONS OFF)
target_compile_options(dem PRIVATE -O2 $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
