# Firmware (firmware/): channel 2, monitors, state machine, configuration, executive.
dz_test_area(firmware)
foreach(t test_channel2 test_state_machine test_monitors test_config_selftest test_wire_adapter)
  dz_add_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE dz_firmware)
endforeach()
# The closed in-process loop: fault injection (test_executive, 0.8 s Release at load 8) and the
# 1e5-cycle clean run with the counting allocator (test_executive_clean, 2.9 s Release at load 8,
# 2e4 cycles under the sanitizers), one binary.
dz_add_test(test_executive test_executive.cpp ${PROJECT_SOURCE_DIR}/tests/noheap/alloc_counter.cpp TIMEOUT 30)
target_link_libraries(test_executive PRIVATE dz_firmware)
target_include_directories(test_executive PRIVATE ${PROJECT_SOURCE_DIR})
# The output filter on delta: its law, and sent <= channel 1/2 in the closed loop (~1 s Release).
dz_add_test(test_output_filter test_output_filter.cpp TIMEOUT 30)
target_link_libraries(test_output_filter PRIVATE dz_firmware)
set_tests_properties(test_executive PROPERTIES ENVIRONMENT "GTEST_FILTER=-*Clean*")
add_test(NAME test_executive_clean COMMAND bash ${PROJECT_SOURCE_DIR}/tests/core/ctest_gtest.sh
                                   $<TARGET_FILE:test_executive> --gtest_filter=*Clean*)
set_tests_properties(test_executive_clean PROPERTIES SKIP_RETURN_CODE ${DZ_TEST_SKIP_CODE})
dz_set_test(test_executive_clean TIMEOUT 60)
# The firmware replay format (tests/replay, docs/firmware-replay.md); < 1 s.
dz_add_test(test_replay_format test_replay_format.cpp)
target_link_libraries(test_replay_format PRIVATE dz_firmware)
target_include_directories(test_replay_format PRIVATE ${PROJECT_SOURCE_DIR})
