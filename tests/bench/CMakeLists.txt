# Google Benchmark binaries (run in Release): every tests/bench/bench_*.cpp becomes its own
# executable linking dz_safety, dz_sim (host tools + libccd; tests/ requires DZ_BUILD_SIM) and
# benchmark. DZ_BENCH_LIBCCD=1 lets the benchmarks include the libccd channel.
find_package(benchmark REQUIRED)
file(GLOB DZ_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${DZ_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE dz_safety dz_sim benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE DZ_BENCH_LIBCCD=1)
  target_compile_options(${name} PRIVATE ${DZ_WARNINGS})
endforeach()
