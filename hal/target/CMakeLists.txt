# Board support of the mps2-an500 (Cortex-M7) / mps2-an386 (Cortex-M4F) QEMU images and the
# images themselves (docs/target-build.md). Configured only in cross builds (DZ_TARGET_ONLY=ON
# with toolchain/arm-none-eabi.cmake). Each image gets a map file and, POST_BUILD, the evidence
# step toolchain/target-evidence.sh (heap symbols, soft-double helpers on the M4F, sizes), which
# fails the build on a violation.
set(DZ_TARGET_LD ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
set(DZ_TARGET_REPORT_DIR ${CMAKE_BINARY_DIR}/report CACHE PATH "Evidence report folder")

add_library(dz_bsp OBJECT startup.cpp faults.cpp semihosting.cpp console.cpp systick.cpp)
target_include_directories(dz_bsp PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(dz_bsp PRIVATE ${DZ_SAFETY_FLAGS} -fno-threadsafe-statics)
# The traps are their own object: the no-heap check needs to see them garbage-collected.
add_library(dz_heap_trap OBJECT heap_trap.cpp)
target_include_directories(dz_heap_trap PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(dz_heap_trap PRIVATE ${DZ_WARNINGS} -fno-exceptions -fno-rtti)

# dz_target_image(<name> [EVIDENCE] SOURCES <src>... [LIBS <lib>...]): <name>.elf linked with the
# board support (and the libraries LIBS, e.g. dz_firmware).
function(dz_target_image name)
  cmake_parse_arguments(IMG "EVIDENCE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${IMG_SOURCES} $<TARGET_OBJECTS:dz_bsp> $<TARGET_OBJECTS:dz_heap_trap>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE ${IMG_LIBS} dz_safety dz_safety_headers)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${DZ_SAFETY_FLAGS} -fno-threadsafe-statics)
  target_link_options(${name} PRIVATE -T${DZ_TARGET_LD} -Wl,-Map,${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${DZ_TARGET_LD})
  if(IMG_EVIDENCE)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${PROJECT_SOURCE_DIR}/toolchain/target-evidence.sh image $<TARGET_FILE:${name}>
              ${DZ_TARGET_CPU} ${DZ_TARGET_REPORT_DIR}
      VERBATIM)
  endif()
endfunction()

# BSP self-test: hello / timer / each fault / each heap trap, chosen on the command line.
dz_target_image(dz_bsp_probe SOURCES bsp_probe.cpp)
# The certification-vector runner (docs/vectors.md): the core in float, no heap.
dz_target_image(dz_vector_runner EVIDENCE SOURCES vector_runner.cpp)
# newlib sinf/cosf/asinf sample dump for the libm comparison (toolchain/vectors/libm_diff.py).
dz_target_image(dz_trig_probe SOURCES trig_probe.cpp)
# The firmware replay image (docs/firmware-replay.md): the executive step() of firmware/ in float,
# fed by a replay file through semihosting.
dz_target_image(dz_fw_replay EVIDENCE SOURCES fw_replay.cpp LIBS dz_firmware)
