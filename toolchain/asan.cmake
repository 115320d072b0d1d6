# Host toolchain for the host-asan preset: clang++ with AddressSanitizer and
# UndefinedBehaviorSanitizer; any UB report aborts the test.
set(CMAKE_CXX_COMPILER clang++)
set(DZ_SANITIZE_FLAGS "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS_INIT "${DZ_SANITIZE_FLAGS}")
# -O1 and line tables instead of RelWithDebInfo's -O2 -g: the optimisation level AddressSanitizer
# recommends, reports still carry file:line. Measured on the largest test source
# (tests/search/test_review_regressions.cpp): 39.7 s of CPU at -O2 -g, 26.1 s at
# -O1 -gline-tables-only. DZ_SANITIZED_BUILD lets the randomised suites run a share of their
# Release counts here (the full counts run in host-release; the sanitizers look for memory and
# UB errors on the same code paths).
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO_INIT "-O1 -gline-tables-only -DNDEBUG -DDZ_SANITIZED_BUILD=1")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-fsanitize=address,undefined")
