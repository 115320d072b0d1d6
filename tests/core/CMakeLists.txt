dz_add_test(test_core test_core.cpp)
add_test(NAME safety_forbidden_constructs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_constructs.sh ${PROJECT_SOURCE_DIR})
add_test(NAME safety_forbidden_constructs_selftest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_constructs.sh ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_fixture)
set_tests_properties(safety_forbidden_constructs_selftest PROPERTIES WILL_FAIL TRUE)
