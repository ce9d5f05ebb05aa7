# suspensionFoam on bad constant/suspensionProperties or particle file: a
# FatalIOError naming file, keyword and value, non-zero exit, nothing written
add_test(NAME case.suspensionInput.badInput
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/badInput ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(case.suspensionInput.badInput PROPERTIES TIMEOUT 300)
