# libFuzzer targets, one per decoder (docs/fuzzing.md). Built only by the `fuzz` preset
# (clang++, -DDZ_BUILD_FUZZ=ON); each links the header-only protocol code, nothing else.
set(DZ_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1)
set(DZ_FUZZ_TARGETS fuzz_robot_state fuzz_speed_command fuzz_human_frame fuzz_diagnostics
                    fuzz_reset_request fuzz_cobs fuzz_can_reassembly fuzz_receiver)
foreach(t ${DZ_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE dz_safety_headers)
  target_compile_options(${t} PRIVATE ${DZ_WARNINGS} ${DZ_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE ${DZ_FUZZ_FLAGS})
endforeach()
add_custom_target(dz_fuzz DEPENDS ${DZ_FUZZ_TARGETS})
