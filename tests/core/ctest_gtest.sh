#!/usr/bin/env bash
# CTest runner of every Google Test binary (tests/CMakeLists.txt, dz_add_test): runs "$@" and
# passes its output and exit status through, except that a binary which exits 0 after skipping
# a test case (gtest's "[  SKIPPED ] N test" summary, e.g. the no-heap proofs under ASan) exits 77,
# the tests' SKIP_RETURN_CODE, so that ctest reports it as skipped, never as passed.
# (SKIP_REGULAR_EXPRESSION alone is not used: ctest lets a matching skip override a failure.)
set -u
out="$("$@" 2>&1)"
rc=$?
printf '%s\n' "$out"
if [ "$rc" -ne 0 ]; then exit "$rc"; fi
if grep -qE '^\[  SKIPPED \] [0-9]+ tests?, listed below' <<<"$out"; then exit 77; fi
exit 0
