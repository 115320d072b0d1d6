# dz fw-sim: the firmware with the emulator models in virtual time (docs/firmware.md "fw-sim").
dz_test_area(fwsim)
# Two 7 s runs compared byte for byte, a 3 s CRC-fault run (~5 s CPU Release). Release only:
# the sanitizer build runs the same code paths in test_executive and the emulators' tests.
if(NOT DZ_TEST_TIMEOUT_SCALE GREATER 1)  # host-asan scales timeouts by 5
add_test(NAME fwsim_determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fwsim_determinism.sh $<TARGET_FILE:dz>
                 ${PROJECT_SOURCE_DIR}/tests/system/host.cfg)
dz_set_test(fwsim_determinism TIMEOUT 120)
# Six 7 s runs with the robot reacting 2-10 ms late (~6 s CPU Release).
add_test(NAME fwsim_command_lag
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fwsim_command_lag.sh $<TARGET_FILE:dz>
                 ${PROJECT_SOURCE_DIR}/tests/system/host.cfg)
dz_set_test(fwsim_command_lag TIMEOUT 120)
endif()
