# Immersed boundary: sum(alpha_s V) equals the sphere volume within 0.5 %
# at d/h = 8, also across cyclic and processor boundaries; smooth in the
# particle position; the row-by-row cell search of the box grid and the
# bucket search give every cell the same alpha_s to 1e-12 (measured 4e-16).
add_test(NAME case.solidFraction.serial
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runCase ${CMAKE_CURRENT_BINARY_DIR}/serial serial)
add_test(NAME case.solidFraction.parallel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runCase ${CMAKE_CURRENT_BINARY_DIR}/parallel parallel)
set_tests_properties(case.solidFraction.serial PROPERTIES TIMEOUT 120)
set_tests_properties(case.solidFraction.parallel PROPERTIES TIMEOUT 120 PROCESSORS 2)
