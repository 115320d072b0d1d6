# HAL (hal/): interfaces, in-memory transports, cannelloni v2, COBS link, host transports on
# 127.0.0.1 (ports picked free by the kernel), SocketCAN conversions; docs/hal.md.
dz_test_area(hal)

dz_add_test(test_hal_api test_hal_api.cpp)
target_link_libraries(test_hal_api PRIVATE dz_hal_api)

dz_add_test(test_hal_host test_hal_host.cpp)
target_link_libraries(test_hal_host PRIVATE dz_hal_host)

# Needs a kernel with PF_CAN and a CAN FD interface (DZ_TEST_CAN_IFACE, default vcan0). Without
# them it skips with the reason (exit 77, ctest "Skipped"); toolchain/test.sh accepts exactly
# this one skip in host-release. docs/hal.md, "SocketCAN live test".
dz_add_test(hal_socketcan_live test_hal_socketcan_live.cpp LABELS hal hal-live-can)
target_link_libraries(hal_socketcan_live PRIVATE dz_hal_host)
