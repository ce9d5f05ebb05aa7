# particleIO: particle and contact-network output of suspensionFoam (HDF5 + XDMF for ParaView,
# plain-text per-particle time series). Pure C++17 + the HDF5 C API; no OpenFOAM.
# See doc/particleIO.md.
cmake_minimum_required(VERSION 3.16)
project(particleIO LANGUAGES C CXX)

# HDF5 (C API). Debian 12 ships only the MPI builds (libhdf5-openmpi-dev); their hdf5.h
# includes mpi.h, so the MPI include directories are needed too. pkg-config's hdf5-openmpi
# (or hdf5) gives both and links the shared libhdf5; CMake's FindHDF5 is the fallback (it
# parses h5pcc and omits MPI, which is then added from FindMPI).
# The library itself never uses MPI: files are written with HDF5's default (sec2) driver.
if(NOT TARGET particleIO::hdf5)
    find_package(PkgConfig QUIET)
    if(PKG_CONFIG_FOUND)
        pkg_search_module(PARTICLEIO_HDF5 QUIET IMPORTED_TARGET GLOBAL hdf5-openmpi hdf5 hdf5-serial)
    endif()
    add_library(particleIO::hdf5 INTERFACE IMPORTED GLOBAL)
    if(PARTICLEIO_HDF5_FOUND)
        message(STATUS "particleIO: HDF5 ${PARTICLEIO_HDF5_VERSION} from pkg-config (${PARTICLEIO_HDF5_MODULE_NAME})")
        target_link_libraries(particleIO::hdf5 INTERFACE PkgConfig::PARTICLEIO_HDF5)
    else()
        set(HDF5_PREFER_PARALLEL TRUE)
        find_package(HDF5 REQUIRED COMPONENTS C)
        message(STATUS "particleIO: HDF5 ${HDF5_VERSION} from FindHDF5 (parallel: ${HDF5_IS_PARALLEL})")
        target_include_directories(particleIO::hdf5 INTERFACE ${HDF5_INCLUDE_DIRS})
        target_compile_definitions(particleIO::hdf5 INTERFACE ${HDF5_DEFINITIONS})
        target_link_libraries(particleIO::hdf5 INTERFACE ${HDF5_LIBRARIES})
        if(HDF5_IS_PARALLEL)
            find_package(MPI REQUIRED COMPONENTS C)
            target_link_libraries(particleIO::hdf5 INTERFACE MPI::MPI_C)
        endif()
    endif()
endif()

add_library(particleIO STATIC
    internal/Hdf5.cpp
    internal/StepSeries.cpp
    StepSeriesWriter.cpp
    ParticleSeriesWriter.cpp
    ContactNetworkWriter.cpp
    TimeSeriesWriter.cpp
)
target_include_directories(particleIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(particleIO PUBLIC particleIO::hdf5)
target_compile_features(particleIO PUBLIC cxx_std_17)
set_target_properties(particleIO PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_EXTENSIONS OFF)
target_compile_options(particleIO PRIVATE -O2 $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
