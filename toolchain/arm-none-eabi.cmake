# Cross toolchain for the TARGET: the Cortex-M7 safety co-processor (single + double precision
# FPU, FPv5-D16, hard-float ABI, Thumb-2), or with DZ_TARGET_CPU=cortex-m4f a Cortex-M4F
# (FPv4-SP-D16: single precision only, the float-only proof). Bare metal (newlib-nano): the
# certified core dz_safety plus, through hal/target/, the board support of the QEMU mps2-an500
# images (start-up, linker script hal/target/mps2_an500.ld; top-level option DZ_TARGET_ONLY=ON;
# see toolchain/target-check.sh, docs/target-build.md).
# Debian packages: gcc-arm-none-eabi, libstdc++-arm-none-eabi-newlib.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "Archiver")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "Ranlib")

# No executable can be linked without a board start-up file and linker script: CMake's compiler
# checks compile a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

if(NOT DEFINED DZ_TARGET_CPU)
  set(DZ_TARGET_CPU cortex-m7)
endif()
if(DZ_TARGET_CPU STREQUAL "cortex-m7")
  set(DZ_TARGET_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
elseif(DZ_TARGET_CPU STREQUAL "cortex-m4f")
  set(DZ_TARGET_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb")
else()
  message(FATAL_ERROR "DZ_TARGET_CPU must be cortex-m7 or cortex-m4f, got '${DZ_TARGET_CPU}'")
endif()
# -fstack-usage writes <object>.su (per-function frame sizes) next to each object; it does not
# change the generated code. -ffunction-sections lets target-check.sh attribute every libm call
# to the function that makes it.
# -fcallgraph-info=su writes <object>.ci (call graph with frame sizes) for toolchain/stack-bound.py.
set(CMAKE_CXX_FLAGS_INIT "${DZ_TARGET_CPU_FLAGS} -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections -fstack-usage -fcallgraph-info=su")
set(CMAKE_C_FLAGS_INIT "${DZ_TARGET_CPU_FLAGS} -ffunction-sections -fdata-sections")
# Images (hal/target/): newlib-nano, no crt0 (hal/target/startup.cpp is the start-up code),
# unused sections dropped; the linker script is added per image.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${DZ_TARGET_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Libraries/headers come from the cross sysroot only; programs (cmake helpers) from the host.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Eigen is header-only and target-independent: use the host's copy (/usr/include/eigen3) through
# its CMake package; an explicit <Pkg>_DIR bypasses the sysroot restriction above.
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Host Eigen3 CMake package (header-only)")
