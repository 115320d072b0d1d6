dz_test_area(unit protocol)
# Protocol tests: codecs, black channel, CAN FD fragmentation, the spec's vectors.
add_library(dz_protocol_vectors_lib STATIC vectors.cpp)
target_include_directories(dz_protocol_vectors_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dz_protocol_vectors_lib PUBLIC dz_protocol)
target_compile_options(dz_protocol_vectors_lib PRIVATE ${DZ_WARNINGS})
# Prints docs/protocol.md appendix A: build/host-release/tests/protocol/protocol_vectors md
add_executable(protocol_vectors protocol_vectors.cpp)
target_link_libraries(protocol_vectors PRIVATE dz_protocol_vectors_lib)
target_compile_options(protocol_vectors PRIVATE ${DZ_WARNINGS})

foreach(t test_crc_cobs test_pdu test_black_channel test_can_fd)
  dz_add_test(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE dz_protocol)
endforeach()

dz_add_test(test_vectors test_vectors.cpp)
target_link_libraries(test_vectors PRIVATE dz_protocol_vectors_lib)
target_compile_definitions(test_vectors PRIVATE DZ_PROTOCOL_DOC="${PROJECT_SOURCE_DIR}/docs/protocol.md")

# No-heap proof of the protocol code (the allocation hook of tests/noheap; skips under ASan).
dz_add_test(test_protocol_noheap test_protocol_noheap.cpp ${PROJECT_SOURCE_DIR}/tests/noheap/alloc_counter.cpp)
target_include_directories(test_protocol_noheap PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_protocol_noheap PRIVATE dz_protocol)

# The fuzz targets' seed corpora replayed without libFuzzer (tests/fuzz/replay_main.cpp): the
# properties of each target hold on every committed input, here and under ASan + UBSan.
foreach(t robot_state speed_command human_frame diagnostics reset_request cobs can_reassembly receiver)
  add_executable(fuzz_replay_${t} ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_${t}.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  target_include_directories(fuzz_replay_${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_replay_${t} PRIVATE dz_safety_headers)
  target_compile_options(fuzz_replay_${t} PRIVATE ${DZ_WARNINGS})
  add_test(NAME fuzz_replay_${t}
           COMMAND fuzz_replay_${t} ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${t})
  dz_set_test(fuzz_replay_${t} LABELS unit protocol fuzz)
endforeach()
