dz_test_area(unit)
dz_add_test(test_core test_core.cpp)
dz_add_test(test_trig test_trig.cpp)

# Static rule check of safety/ and firmware/ (no heap, exceptions, RTTI, dynamic Eigen, ...).
add_test(NAME safety_forbidden_constructs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_constructs.sh ${PROJECT_SOURCE_DIR})
dz_set_test(safety_forbidden_constructs LABELS static)

# Self-test of the rule check on a fixture: it must exit 1 and report exactly the fixture's bad
# lines, in order (any other failure, e.g. a missing file or a broken pattern, fails the test).
# PASS_REGULAR_EXPRESSION ignores the exit status, so the command prints it for the regex.
add_test(NAME safety_forbidden_constructs_selftest
         COMMAND bash -c "bash \"$0\" \"$1\"; echo \"exit status $?\""
                 ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_constructs.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_fixture)
dz_set_test(safety_forbidden_constructs_selftest LABELS static selftest)
set(line "[^\n]*\n")
set(bad "safety/bad.hpp:")
set_tests_properties(safety_forbidden_constructs_selftest PROPERTIES PASS_REGULAR_EXPRESSION
  "^forbidden constructs in certified code:\n${bad}4:#include <vector>\n${bad}5:${line}${bad}7:${line}${bad}8:${line}${bad}9:${line}${bad}10:${line}${bad}11:${line}exit status 1\n$")

# Documentation checks: the safety manual's stamp matches safety/, docs stand alone.
add_test(NAME docs_safety_manual_stamp
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_manual_stamp.sh ${PROJECT_SOURCE_DIR})
dz_set_test(docs_safety_manual_stamp LABELS docs TIMEOUT 30)
set_tests_properties(docs_safety_manual_stamp PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME docs_stand_alone COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.sh ${PROJECT_SOURCE_DIR})
dz_set_test(docs_stand_alone LABELS docs TIMEOUT 30)
