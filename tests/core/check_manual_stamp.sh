#!/usr/bin/env bash
# ctest docs_safety_manual_stamp: fails when the certified core safety/ changed since
# docs/safety-manual.md was stamped, so that the manual is reviewed with every change of the core.
# The stamp is the git tree hash of safety/ (toolchain/safety-tree-hash.sh), which does not depend
# on docs/ or on the commit that records it. Exit 77 (skipped) outside a git work tree.
# Usage: tests/core/check_manual_stamp.sh [repository root]
set -euo pipefail
root=${1:-$(dirname "$0")/../..}
cd "$root"
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "docs_safety_manual_stamp: SKIPPED: $PWD is not a git work tree (the stamp is a git tree hash)"
  exit 77
fi
stamped=$(sed -n 's/.*Certified-core stamp: `safety\/` tree `\([0-9a-f]\{40\}\)`.*/\1/p' docs/safety-manual.md)
actual=$(bash toolchain/safety-tree-hash.sh)
if [ -z "$stamped" ]; then
  echo "docs_safety_manual_stamp: FAILED: no 'Certified-core stamp: \`safety/\` tree \`<40 hex>\`' line in docs/safety-manual.md" >&2
  exit 1
fi
if [ "$stamped" != "$actual" ]; then
  cat >&2 <<MSG
docs_safety_manual_stamp: FAILED: safety/ changed since docs/safety-manual.md was stamped
  (manual: safety/ tree $stamped, work tree: $actual).
  Review docs/safety-manual.md against the change (requirements, fail-safe table, tests), then
  re-stamp it with:  toolchain/regen-docs.sh manual-stamp
  and run toolchain/check-manual-tests.sh to check that every test it cites exists.
MSG
  exit 1
fi
echo "docs_safety_manual_stamp: OK (safety/ tree $actual)"
