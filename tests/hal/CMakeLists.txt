# HAL (hal/): interfaces, in-memory transports, cannelloni v2, COBS link, host transports on
# 127.0.0.1 (ports picked free by the kernel), SocketCAN conversions; docs/hal.md.
dz_test_area(hal)

dz_add_test(test_hal_api test_hal_api.cpp)
target_link_libraries(test_hal_api PRIVATE dz_hal_api)

dz_add_test(test_hal_host test_hal_host.cpp)
target_link_libraries(test_hal_host PRIVATE dz_hal_host dz_safety_headers)

dz_add_test(test_hal_transport_spec test_hal_transport_spec.cpp)
target_link_libraries(test_hal_transport_spec PRIVATE dz_hal_host)

# Needs a kernel with PF_CAN and a CAN FD interface (DZ_TEST_CAN_IFACE, default vcan0). Without
# them it skips with the reason (exit 77, ctest "Skipped"); toolchain/test.sh accepts exactly
# this one skip in host-release. docs/hal.md, "SocketCAN live test".
dz_add_test(hal_socketcan_live test_hal_socketcan_live.cpp LABELS hal hal-live-can)
target_link_libraries(hal_socketcan_live PRIVATE dz_hal_host)

# Wireshark dissector (sim/wireshark/dangerzone.lua): a pcap of good and corrupted PDUs over UDP
# and inside cannelloni, written with the protocol's encoders, decoded by tshark; the script
# asserts the decoded fields and the expert info of every corrupted frame (docs/wireshark.md).
add_executable(hal_wireshark_pcap wireshark_pcap.cpp)
target_link_libraries(hal_wireshark_pcap PRIVATE dz_hal_api dz_safety_headers)
target_compile_options(hal_wireshark_pcap PRIVATE ${DZ_WARNINGS})
add_test(NAME hal_wireshark_dissector
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_dissector.py
                 --pcap-tool $<TARGET_FILE:hal_wireshark_pcap>
                 --lua ${PROJECT_SOURCE_DIR}/sim/wireshark/dangerzone.lua
                 --out ${CMAKE_CURRENT_BINARY_DIR}/dangerzone_test.pcap)
dz_set_test(hal_wireshark_dissector LABELS hal wireshark TIMEOUT 60)
