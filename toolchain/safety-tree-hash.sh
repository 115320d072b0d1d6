#!/usr/bin/env bash
# Prints the git tree hash of the certified core safety/ as it is in the work tree (tracked files,
# uncommitted edits included). Equal to `git rev-parse HEAD:safety` when safety/ is committed and
# clean. The stamp of docs/safety-manual.md (toolchain/regen-docs.sh manual-stamp,
# tests/core/check_manual_stamp.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
idx=$(mktemp)
trap 'rm -f "$idx"' EXIT
export GIT_INDEX_FILE="$idx"
git read-tree HEAD
git add -A -- safety
git write-tree --prefix=safety/
