# Firmware (firmware/): channel 2, monitors, state machine, configuration, executive.
dz_test_area(firmware)
foreach(t test_channel2 test_state_machine test_monitors test_config_selftest)
  dz_add_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE dz_firmware)
endforeach()
# The closed in-process loop: 1e5-cycle clean run with the counting allocator, fault injection.
dz_add_test(test_executive test_executive.cpp ${PROJECT_SOURCE_DIR}/tests/noheap/alloc_counter.cpp TIMEOUT 120)
target_link_libraries(test_executive PRIVATE dz_firmware)
target_include_directories(test_executive PRIVATE ${PROJECT_SOURCE_DIR})
