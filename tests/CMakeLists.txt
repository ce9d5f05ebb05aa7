# suspensionFoam test suite: GoogleTest unit tests (libdem) and case tests
# (tiny OpenFOAM cases compared with analytic results).
#
# Configured and run by ./Alltest; needs the environment of etc/bashrc for
# the case tests (the solver must already be built by ./Allwmake).
cmake_minimum_required(VERSION 3.18)
project(suspensionFoamTests LANGUAGES CXX)

if(NOT DEFINED ENV{SUSPENSIONFOAM_DIR})
    message(FATAL_ERROR "tests/: source etc/bashrc first (SUSPENSIONFOAM_DIR is not set)")
endif()
set(SUSPENSIONFOAM_DIR $ENV{SUSPENSIONFOAM_DIR})

if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

# libdem and its unit tests
if(EXISTS ${SUSPENSIONFOAM_DIR}/src/dem/CMakeLists.txt)
    add_subdirectory(${SUSPENSIONFOAM_DIR}/src/dem ${CMAKE_BINARY_DIR}/src/dem)
    add_subdirectory(unit/dem)
endif()

# particleIO (HDF5/XDMF writers) and its h5py / ParaView checks
if(EXISTS ${SUSPENSIONFOAM_DIR}/src/particleIO/CMakeLists.txt)
    add_subdirectory(${SUSPENSIONFOAM_DIR}/src/particleIO ${CMAKE_BINARY_DIR}/src/particleIO)
    add_subdirectory(unit/particleIO)
endif()

# The FFT pressure solver's kernel (src/fftPoisson/kernel: FFTW, no OpenFOAM)
if(EXISTS ${SUSPENSIONFOAM_DIR}/src/fftPoisson/kernel/channelPoisson.C)
    add_subdirectory(unit/fftPoisson)
endif()

# Case tests
add_subdirectory(cases/fftPoisson)
add_subdirectory(cases/planeCouette)
add_subdirectory(cases/solidFraction)
add_subdirectory(cases/shearCellSetup)

# Post-processing (python): fits, tables, plots
add_subdirectory(post)
add_subdirectory(cases/validation)
add_subdirectory(cases/restart)
add_subdirectory(cases/shearCell)
add_subdirectory(cases/suspensionInput)
