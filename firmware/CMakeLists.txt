# Firmware code that runs on the safety co-processor. Header-only templates plus explicit
# instantiation units compiled with the safety flags (warnings as errors, no exceptions, no
# RTTI), so every template is checked on the host and, in the target-m7 preset, for the M7.
add_subdirectory(protocol)

# The safety function's firmware (docs/firmware.md): channel 2, monitors, state machine,
# configuration, executive. Header templates on the scalar; instantiate.cpp compiles the float
# (target) and double (host reference) instantiations with the safety flags, here and for the M7.
add_library(dz_firmware STATIC ${CMAKE_CURRENT_SOURCE_DIR}/instantiate.cpp)
target_link_libraries(dz_firmware PUBLIC dz_safety dz_protocol)
target_compile_options(dz_firmware PRIVATE ${DZ_SAFETY_FLAGS})
