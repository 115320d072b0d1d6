# Firmware (firmware/): channel 2, monitors, state machine, configuration, executive.
dz_test_area(firmware)
foreach(t test_channel2 test_state_machine test_monitors test_config_selftest test_executive)
  dz_add_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE dz_firmware)
endforeach()
