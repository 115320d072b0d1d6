# Target tests (label `target`): the cross-built images (preset cortex-m7, built by
# toolchain/test.sh's target phase into DZ_TARGET_BUILD_DIR) run under qemu-system-arm
# -M mps2-an500. A missing image is a failure, not a skip.
dz_test_area(target)
set(DZ_TARGET_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/cortex-m7 CACHE PATH "cortex-m7 preset build directory")
set(script ${CMAKE_CURRENT_SOURCE_DIR}/target_tests.sh)
# TIMEOUT: measured on the loaded 2-core machine (load average 7): bsp 14 s, vectors 10 s,
# evidence 59 s (it re-runs the small set and compiles the stack-bound self-test programs).
foreach(case bsp vectors evidence)
  add_test(NAME target_${case} COMMAND bash ${script} ${case} ${DZ_TARGET_BUILD_DIR} $<TARGET_FILE:dz>
                                       ${CMAKE_CURRENT_BINARY_DIR}/${case})
endforeach()
dz_set_test(target_bsp TIMEOUT 120)
dz_set_test(target_vectors TIMEOUT 120)
dz_set_test(target_evidence TIMEOUT 300)
# The firmware on the target (docs/firmware-replay.md): the deterministic `ci` and `full`
# replays (about 2 100 and 17 800 cycles) through dz_fw_replay under QEMU, every cycle's outputs
# bit-identical to the host float build, every cycle within the 1 ms cycle budget (480 000
# instructions); a corrupted replay is refused on both sides. About 15 s.
add_test(NAME target_fw_replay COMMAND bash ${script} fwreplay ${DZ_TARGET_BUILD_DIR} $<TARGET_FILE:dzfw-replay>
                                       ${CMAKE_CURRENT_BINARY_DIR}/fwreplay)
dz_set_test(target_fw_replay TIMEOUT 120)
# The same firmware on the float-only Cortex-M4F (preset cortex-m4f, built by toolchain/test.sh;
# QEMU mps2-an386): its image links no double operation (the evidence step), and over the ci
# replay every output is bit-identical to the host float build. Instruction counts are reported,
# not budgeted (the M4F is not the product target). About 3 s.
set(DZ_TARGET_M4F_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/cortex-m4f CACHE PATH "cortex-m4f preset build directory")
add_test(NAME target_fw_replay_m4f COMMAND bash ${script} fwreplay-m4f ${DZ_TARGET_M4F_BUILD_DIR} $<TARGET_FILE:dzfw-replay>
                                           ${CMAKE_CURRENT_BINARY_DIR}/fwreplay-m4f)
dz_set_test(target_fw_replay_m4f TIMEOUT 120)
