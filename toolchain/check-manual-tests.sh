#!/usr/bin/env bash
# Checks that every test cited in the requirement table of docs/safety-manual.md exists.
# A cited gtest name `Suite.Name` or pattern `Suite.*` must match a test listed by
# `<binary> --gtest_list_tests` of some test binary of the build; a cited `ctest:NAME` must be a
# test known to ctest there. Needs a build of all the tests (cmake --build --preset host-release).
# Prints every missing name with its requirement ID; exit 1 if any is missing.
# Usage: toolchain/check-manual-tests.sh [build-dir]     (default build/host-release)
#        toolchain/check-manual-tests.sh --sources       no build: read TEST(...) macros and
#                                                        add_test / dz_add_test names from tests/
set -euo pipefail
cd "$(dirname "$0")/.."
names=$(mktemp); trap 'rm -f "$names"' EXIT
if [ "${1:-}" = "--sources" ]; then
  grep -rhoE '^ *(TEST|TEST_F|TEST_P|TYPED_TEST)\( *[A-Za-z0-9_]+, *[A-Za-z0-9_]+' tests \
    | sed -E 's/^ *[A-Z_]+\( *//; s/, */./' >>"$names"
  grep -rhoE '(add_test\(NAME|dz_add_test\() *[A-Za-z0-9_]+' tests --include=CMakeLists.txt \
    | sed -E 's/.*[( ]([A-Za-z0-9_]+)$/ctest:\1/' >>"$names"
else
  build=${1:-build/host-release}
  [ -d "$build/tests" ] || { echo "check-manual-tests: no build in $build (cmake --preset host-release && cmake --build --preset host-release), or use --sources" >&2; exit 2; }
  while IFS= read -r exe; do
    "$exe" --gtest_list_tests 2>/dev/null | awk '/^[^ ]/ { suite = $1; next } /^  / { print suite $1 }' \
      | sed -E 's|/[0-9]+\.|.|; s|/[0-9]+$||' >>"$names" || true   # typed / parameterised: Suite/0.Name/1
  done < <(find "$build/tests" -maxdepth 2 -type f -executable -name 'test_*')
  ctest --test-dir "$build" -N 2>/dev/null | sed -n 's/^ *Test *#[0-9]*: *//p' | sed 's/^/ctest:/' >>"$names"
  unbuilt=$(grep -o '^ctest:test_[A-Za-z0-9_]*' "$names" | sed 's/^ctest://' | while read -r t; do
    [ -n "$(find "$build/tests" -maxdepth 2 -type f -executable -name "$t")" ] || echo "$t"; done | tr '\n' ' ')
  [ -z "$unbuilt" ] || echo "check-manual-tests: not built (their tests count as missing): $unbuilt"
fi
[ -s "$names" ] || { echo "check-manual-tests: found no tests" >&2; exit 2; }
missing=0; cited=0
# Rows of the requirement table: | SR-nn | ... | `Test.A`, `Suite.*`, `ctest:name` |
while IFS= read -r row; do
  id=$(sed -n 's/^| *\(SR-[0-9]*\) *|.*/\1/p' <<<"$row")
  tests=$(awk -F'|' '{ print $(NF-1) }' <<<"$row")
  for t in $(grep -o '`[^`]*`' <<<"$tests" | tr -d '`'); do
    cited=$((cited + 1))
    pat=$(sed 's/[.]/\\./g; s/[*]/.*/g' <<<"$t")
    if ! grep -Eq "^${pat}\$" "$names"; then echo "$id: $t: not found"; missing=$((missing + 1)); fi
  done
done < <(grep -E '^\| *SR-[0-9]+ *\|' docs/safety-manual.md)
echo "check-manual-tests: $cited cited tests, $missing missing"
[ "$missing" = 0 ]
