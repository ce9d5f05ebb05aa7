# startFrom latestTime continues a run exactly (bit for bit)
add_test(NAME case.restart.exact
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runCase ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(case.restart.exact PROPERTIES TIMEOUT 300)
# The same with the first step in 40 start-up sub-steps, the restart after
# 20 of them (controlDict startUpSubSteps)
add_test(NAME case.restart.startUpSubSteps
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runCase ${CMAKE_CURRENT_BINARY_DIR}/startUp 40)
set_tests_properties(case.restart.startUpSubSteps PROPERTIES TIMEOUT 300)
# Restart after decomposePar: 20 serial + 20 steps on 2 ranks = 40 serial
add_test(NAME case.restart.parallel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runParallelRestart ${CMAKE_CURRENT_BINARY_DIR}/parallel)
set_tests_properties(case.restart.parallel PROPERTIES TIMEOUT 300 PROCESSORS 2)
