# dz_protocol: the wire codecs (firmware/protocol) and the black-channel receivers
# (firmware/black_channel), docs/protocol.md. Depends on safety/core for the capacities.
add_library(dz_protocol STATIC instantiate.cpp)
target_link_libraries(dz_protocol PUBLIC dz_safety_headers)
target_compile_options(dz_protocol PRIVATE ${DZ_SAFETY_FLAGS})
