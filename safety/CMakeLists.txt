# The certified core: header-only templates on the scalar type, plus explicit
# instantiations (float and double) compiled with the safety flags so that every
# template is checked under -Werror, -fno-exceptions and -fno-rtti.
add_library(dz_safety_headers INTERFACE)
target_include_directories(dz_safety_headers INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dz_safety_headers INTERFACE Eigen3::Eigen)
# EIGEN_NO_MALLOC: any dynamic Eigen allocation asserts. EIGEN_DONT_VECTORIZE is
# not set: fixed-size vectorisation never allocates.
target_compile_definitions(dz_safety_headers INTERFACE EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)
# Reproducible IEEE arithmetic on every compiler (docs/numerics.md): no contraction of a*b+c
# into one FMA. Defaults differ (gcc: fast, across statements; clang 14: on, within a statement)
# and on an FMA target (-march=haswell, Cortex-M7/A) they give different roundings, e.g. in the
# 2x2 determinants of the signed-volume sub-algorithm. INTERFACE: every TU that instantiates the
# safety templates (tests, sim, benchmarks) compiles them the same way. No-op on x86-64 baseline.
# -fno-math-errno: sqrt/sqrtf become the bare hardware instruction; otherwise GCC calls libm for
# negative arguments only to write errno, a global side effect in a core that has none
# (docs/target-build.md). Results are unchanged (IEEE sqrt either way).
target_compile_options(dz_safety_headers INTERFACE -ffp-contract=off -fno-math-errno)

file(GLOB_RECURSE DZ_SAFETY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dz_safety STATIC ${DZ_SAFETY_SOURCES})
target_link_libraries(dz_safety PUBLIC dz_safety_headers)
target_compile_options(dz_safety PRIVATE ${DZ_SAFETY_FLAGS})
