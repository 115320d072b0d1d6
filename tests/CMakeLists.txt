find_package(GTest REQUIRED)

# Every CTest test has LABELS and a TIMEOUT (checked at the end of each area directory).
# TIMEOUT values are Release seconds: at least 4x the test's time measured by toolchain/test.sh
# on a loaded 2-core machine (ctest -j2, load average 5-7), at least 30 s, and at least 2x the
# ASan time once multiplied by DZ_TEST_TIMEOUT_SCALE (host-asan: 5; the tests above 5 s note
# both times next to their TIMEOUT). host-debug's 20 is an estimate (unoptimised Eigen).
set(DZ_TEST_TIMEOUT_SCALE 1 CACHE STRING "Integer factor applied to every test TIMEOUT")
set(DZ_TEST_TIMEOUT_DEFAULT 30)
# Exit status of tests/core/ctest_gtest.sh for a binary that skipped a case: ctest shows "Skipped".
set(DZ_TEST_SKIP_CODE 77)

# dz_test_area(<label>...): call first in each area's CMakeLists.txt. Sets the area's default
# LABELS and checks, once the directory is done, that every test in it has LABELS and TIMEOUT
# (so a plain add_test() without them is a configure error).
macro(dz_test_area)
  set(DZ_AREA_LABELS ${ARGN})
  set_property(GLOBAL APPEND PROPERTY DZ_TEST_AREAS ${CMAKE_CURRENT_SOURCE_DIR})
  cmake_language(DEFER CALL dz_check_test_properties)
endmacro()

function(dz_check_test_properties)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t ${tests})
    get_test_property(${t} TIMEOUT timeout)
    get_test_property(${t} LABELS labels)
    if(NOT timeout OR NOT labels)
      message(FATAL_ERROR "test ${t} (${CMAKE_CURRENT_SOURCE_DIR}) needs LABELS and TIMEOUT: "
                          "add it with dz_add_test/dz_set_test (tests/CMakeLists.txt)")
    endif()
  endforeach()
endfunction()

# dz_set_test(<test> [TIMEOUT <release s>] [LABELS <label>...]): LABELS default to the area's.
function(dz_set_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "TIMEOUT" "LABELS")
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "dz_set_test(${name}): unexpected ${T_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT ${DZ_TEST_TIMEOUT_DEFAULT})
  endif()
  if(NOT T_LABELS)
    set(T_LABELS ${DZ_AREA_LABELS})
  endif()
  math(EXPR timeout "${T_TIMEOUT} * ${DZ_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "${T_LABELS}")
endfunction()

# dz_add_test(<name> <source>... [TIMEOUT <release s>] [LABELS <label>...]): one gtest binary,
# run through ctest_gtest.sh so that a skipped case shows as skipped.
function(dz_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "TIMEOUT" "LABELS")
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE dz_safety GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${DZ_WARNINGS})
  add_test(NAME ${name} COMMAND bash ${PROJECT_SOURCE_DIR}/tests/core/ctest_gtest.sh
                                $<TARGET_FILE:${name}>)
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE ${DZ_TEST_SKIP_CODE})
  set(args)
  if(T_TIMEOUT)
    list(APPEND args TIMEOUT ${T_TIMEOUT})
  endif()
  if(T_LABELS)
    list(APPEND args LABELS ${T_LABELS})
  endif()
  dz_set_test(${name} ${args})
endfunction()

# Each area owns a subdirectory with its own CMakeLists.txt; a missing one is a configure error
# (add_subdirectory fails), never a silently smaller suite. tests/sim needs the host tools.
if(NOT DZ_BUILD_SIM)
  message(FATAL_ERROR "DZ_BUILD_TESTS needs DZ_BUILD_SIM (tests/sim tests the dz CLI); "
                      "configure with -DDZ_BUILD_TESTS=OFF to build without tests")
endif()
set(DZ_TEST_AREA_DIRS core kinematics danger_zone gjk search noheap sim protocol hal firmware target simloop system fwsim)
foreach(area ${DZ_TEST_AREA_DIRS})
  add_subdirectory(${area})
endforeach()
get_property(areas GLOBAL PROPERTY DZ_TEST_AREAS)
list(LENGTH areas n_areas)
list(LENGTH DZ_TEST_AREA_DIRS n_dirs)
if(NOT n_areas EQUAL n_dirs)
  message(FATAL_ERROR "every tests/<area>/CMakeLists.txt must call dz_test_area() first")
endif()

if(DZ_BUILD_BENCH)
  add_subdirectory(bench)
endif()
