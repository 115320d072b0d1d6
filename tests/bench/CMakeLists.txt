# Google Benchmark binaries (run in Release): every tests/bench/bench_*.cpp becomes its own
# executable linking dz_safety, dz_sim (when present: host tools + libccd) and benchmark.
# With dz_sim, DZ_BENCH_LIBCCD=1 is defined so benchmarks can include the libccd channel.
find_package(benchmark REQUIRED)
file(GLOB DZ_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${DZ_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE dz_safety benchmark::benchmark)
  if(TARGET dz_sim)
    target_link_libraries(${name} PRIVATE dz_sim)
    target_compile_definitions(${name} PRIVATE DZ_BENCH_LIBCCD=1)
  endif()
  target_compile_options(${name} PRIVATE ${DZ_WARNINGS})
endforeach()
