# Host toolchain for the host-asan preset: clang++ with AddressSanitizer and
# UndefinedBehaviorSanitizer; any UB report aborts the test.
set(CMAKE_CXX_COMPILER clang++)
set(DZ_SANITIZE_FLAGS "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS_INIT "${DZ_SANITIZE_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-fsanitize=address,undefined")
