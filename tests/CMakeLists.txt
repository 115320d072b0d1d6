find_package(GTest REQUIRED)

# Each area owns a subdirectory with its own CMakeLists.txt.
function(dz_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dz_safety GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${DZ_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

foreach(area core kinematics geometry danger_zone gjk search noheap sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

if(DZ_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
