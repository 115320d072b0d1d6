dz_test_area(unit protocol)
dz_add_test(test_crc_cobs test_crc_cobs.cpp)
target_include_directories(test_crc_cobs PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_crc_cobs PRIVATE dz_protocol)
