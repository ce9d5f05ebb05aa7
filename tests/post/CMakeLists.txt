# Post-processing tests (bin/rheology, bin/suspensionPost; doc/postProcessing.md).
#   post.fits    the fits recover the seed's Table I coefficients (mu_f = 0.15) from synthetic
#                data with 1 % noise; alpha_mu by collapse; chi and stress-split fits;
#                calibration of the standard errors over 40 noise realisations
#   post.table   collect round trip on synthetic summary.json files (library and CLI);
#                rheology.dat restarts, unknown columns, truncated lines, stale rows of an
#                earlier run dropped with a warning (issue 12)
#   post.plots   the figures are non-empty PNGs (collect, case, library)
#   post.collapse  the collapse quantified (scatter at fixed and fitted alphas, the confidence
#                in alpha_mu < alpha_phi by resampling, chi's rise with St) on synthetic sweeps
#   post.report  suspensionPost report on a synthetic sweep: cost, check, Fig. 5, and the page
#                a function of results.json alone
#   post.network the force-network renders (pvbatch under xvfb-run) of a synthetic contacts.h5:
#                three PNGs with colour, counts and force ratios in the JSON (seed Fig. 3)
#   post.errors  malformed summary.json / rheology.dat and empty sweeps: clear errors naming the
#                file and key, non-zero exit
# Python's unittest with Debian's /usr/bin/python3 (numpy, scipy, matplotlib); no pytest, no
# compiler. Exit 77 (CTest SKIP) when no python3 is found. Needs SUSPENSIONFOAM_DIR (repo root)
# from the parent; falls back to this directory's grandparent.

if(NOT DEFINED SUSPENSIONFOAM_DIR)
    get_filename_component(SUSPENSIONFOAM_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()

find_program(POST_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT POST_PYTHON3)
    find_program(POST_PYTHON3 NAMES python3)
endif()

foreach(name fits table plots errors collapse report network)
    if(POST_PYTHON3)
        add_test(NAME post.${name}
                 COMMAND ${POST_PYTHON3} -m unittest -v test_${name}
                 WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    else()
        add_test(NAME post.${name} COMMAND sh -c "echo 'SKIP: no python3 found'; exit 77")
    endif()
    # PYTHONDONTWRITEBYTECODE: no __pycache__ in the source tree; MPLBACKEND: never a display
    set_tests_properties(post.${name} PROPERTIES
        SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS post
        ENVIRONMENT "PYTHONPATH=${SUSPENSIONFOAM_DIR}/bin:${CMAKE_CURRENT_SOURCE_DIR};SUSPENSIONFOAM_DIR=${SUSPENSIONFOAM_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endforeach()
