# The FFT kernel alone (src/fftPoisson/kernel, no OpenFOAM): exact against
# the 7-point operator on manufactured solutions, serial and on 2 and 3 MPI
# ranks (uneven slabs, a rank without planes).
find_package(MPI REQUIRED COMPONENTS CXX)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)

add_executable(fftPoisson_channelPoisson
    testChannelPoisson.cpp
    ${SUSPENSIONFOAM_DIR}/src/fftPoisson/kernel/channelPoisson.C)
set_source_files_properties(${SUSPENSIONFOAM_DIR}/src/fftPoisson/kernel/channelPoisson.C
    PROPERTIES LANGUAGE CXX)
target_include_directories(fftPoisson_channelPoisson PRIVATE
    ${SUSPENSIONFOAM_DIR}/src/fftPoisson/kernel ${FFTW3_INCLUDE_DIR})
target_link_libraries(fftPoisson_channelPoisson PRIVATE MPI::MPI_CXX ${FFTW3_LIBRARY})
target_compile_options(fftPoisson_channelPoisson PRIVATE -O2)

set(mpiEnv "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
add_test(NAME fftPoisson.kernel.serial COMMAND fftPoisson_channelPoisson)
foreach(n 2 3)
    add_test(NAME fftPoisson.kernel.ranks${n}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n}
                     $<TARGET_FILE:fftPoisson_channelPoisson>)
    set_tests_properties(fftPoisson.kernel.ranks${n} PROPERTIES PROCESSORS ${n})
endforeach()
set_tests_properties(fftPoisson.kernel.serial fftPoisson.kernel.ranks2
    fftPoisson.kernel.ranks3 PROPERTIES TIMEOUT 60 ENVIRONMENT "${mpiEnv}")
