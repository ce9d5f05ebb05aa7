# FFT pressure solver (src/fftPoisson, doc/pressureSolver.md) with
# Test-fftPoisson on a 16 x 12 x 12 periodic-wall box: the direct solve is
# exact (1 iteration, 1e-10) on the manufactured discrete solution; with a
# variable coefficient FFTPCG meets the tolerance as GAMG does; serial, 2
# ranks in y slabs, 2 ranks redistributed; and the refusals.
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(script ${CMAKE_CURRENT_SOURCE_DIR}/runCase)
foreach(mode serial parallel redistribute refuseDecomposition refuseSplitPlane
        refuseNonUniform refuseNonPeriodic)
    add_test(NAME case.fftPoisson.${mode} COMMAND ${script} ${work}/${mode} ${mode})
    set_tests_properties(case.fftPoisson.${mode} PROPERTIES TIMEOUT 120)
endforeach()
set_tests_properties(case.fftPoisson.parallel case.fftPoisson.redistribute
    case.fftPoisson.refuseDecomposition case.fftPoisson.refuseSplitPlane
    PROPERTIES PROCESSORS 2)
