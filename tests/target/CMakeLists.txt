# Target tests (label `target`): the cross-built images (preset cortex-m7, built by
# toolchain/test.sh's target phase into DZ_TARGET_BUILD_DIR) run under qemu-system-arm
# -M mps2-an500. A missing image is a failure, not a skip.
dz_test_area(target)
set(DZ_TARGET_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/cortex-m7 CACHE PATH "cortex-m7 preset build directory")
set(script ${CMAKE_CURRENT_SOURCE_DIR}/target_tests.sh)
foreach(case bsp vectors evidence)
  add_test(NAME target_${case} COMMAND bash ${script} ${case} ${DZ_TARGET_BUILD_DIR} $<TARGET_FILE:dz>
                                       ${CMAKE_CURRENT_BINARY_DIR}/${case})
  dz_set_test(target_${case} TIMEOUT 120)
endforeach()
