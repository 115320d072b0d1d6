dz_add_test(test_core test_core.cpp)
add_test(NAME safety_forbidden_constructs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_constructs.sh ${PROJECT_SOURCE_DIR})
add_test(NAME safety_forbidden_constructs_selftest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_constructs.sh ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_fixture)
set_tests_properties(safety_forbidden_constructs_selftest PROPERTIES WILL_FAIL TRUE)
add_test(NAME docs_safety_manual_stamp
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_manual_stamp.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_safety_manual_stamp PROPERTIES TIMEOUT 30 LABELS "docs" SKIP_RETURN_CODE 77)
add_test(NAME docs_stand_alone COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_stand_alone PROPERTIES TIMEOUT 30 LABELS "docs")
