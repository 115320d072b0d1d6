# The certified core: header-only templates on the scalar type, plus explicit
# instantiations (float and double) compiled with the safety flags so that every
# template is checked under -Werror, -fno-exceptions and -fno-rtti.
add_library(dz_safety_headers INTERFACE)
target_include_directories(dz_safety_headers INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dz_safety_headers INTERFACE Eigen3::Eigen)
# EIGEN_NO_MALLOC: any dynamic Eigen allocation asserts. EIGEN_DONT_VECTORIZE is
# not set: fixed-size vectorisation never allocates.
target_compile_definitions(dz_safety_headers INTERFACE EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)

file(GLOB_RECURSE DZ_SAFETY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dz_safety STATIC ${DZ_SAFETY_SOURCES})
target_link_libraries(dz_safety PUBLIC dz_safety_headers)
target_compile_options(dz_safety PRIVATE ${DZ_SAFETY_FLAGS})
