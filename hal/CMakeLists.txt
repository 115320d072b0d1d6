# hal/api: target-safe interfaces and portable implementations (header-only: no heap, no
# exceptions, no OS types; docs/hal.md). hal/host: the POSIX implementations (host only, may use
# the STL). hal/target: the board support (its own CMake, not included here).
add_library(dz_hal_api INTERFACE)
target_include_directories(dz_hal_api INTERFACE ${PROJECT_SOURCE_DIR})
# Every hal/api header compiled once with the safety flags (and, in the target-m7 preset, for
# the M7), so that the interfaces are checked under -fno-exceptions -fno-rtti -Werror.
add_library(dz_hal_api_check STATIC api/check_headers.cpp)
target_link_libraries(dz_hal_api_check PUBLIC dz_hal_api)
target_compile_options(dz_hal_api_check PRIVATE ${DZ_SAFETY_FLAGS})
if(DZ_TARGET_ONLY)
  return()
endif()

file(GLOB DZ_HAL_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
add_library(dz_hal_host STATIC ${DZ_HAL_HOST_SOURCES})
target_link_libraries(dz_hal_host PUBLIC dz_hal_api)
target_compile_options(dz_hal_host PRIVATE ${DZ_WARNINGS})
