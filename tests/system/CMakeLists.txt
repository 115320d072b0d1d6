dz_test_area(system)
# Strict numeric options of dzfw and the emulators (no link is opened: runs under ASan too).
add_test(NAME system_cli_options COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_options.sh
                                         $<TARGET_FILE:dzfw> $<TARGET_FILE:dz>)
dz_set_test(system_cli_options)
# The three processes on 127.0.0.1 (docs/firmware.md "System tests"). Release only: under the
# sanitizers the 2 ms loops of three processes on a shared host are not representative.
if(NOT DZ_TEST_TIMEOUT_SCALE GREATER 1)  # host-asan scales timeouts by 5
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME system_closed_loop
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/system_test.py
                   $<TARGET_FILE:dzfw> $<TARGET_FILE:dz> ${CMAKE_CURRENT_SOURCE_DIR}/host.cfg --only clean)
  dz_set_test(system_closed_loop TIMEOUT 150)  # 50-65 s + the fw-sim references (7 s CPU per 28 s)
  add_test(NAME system_faults
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/system_test.py
                   $<TARGET_FILE:dzfw> $<TARGET_FILE:dz> ${CMAKE_CURRENT_SOURCE_DIR}/host.cfg --only faults)
  dz_set_test(system_faults TIMEOUT 120)
  set_tests_properties(system_closed_loop system_faults PROPERTIES RUN_SERIAL TRUE)
endif()
