# Firmware code that runs on the safety co-processor. Header-only templates plus explicit
# instantiation units compiled with the safety flags (warnings as errors, no exceptions, no
# RTTI), so every template is checked on the host and, in the target-m7 preset, for the M7.
add_subdirectory(protocol)
