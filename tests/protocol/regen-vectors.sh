#!/usr/bin/env bash
# Regenerates docs/protocol.md appendix A (between the protocol-vectors markers) and
# tests/protocol/vectors_hex.inc from the vectors of tests/protocol/vectors.cpp.
# Usage: bash tests/protocol/regen-vectors.sh [build-dir]   (default build/host-release)
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build/host-release}"
cmake --build "$build" --target protocol_vectors -j1 >/dev/null
tool="$build/tests/protocol/protocol_vectors"
"$tool" inc > tests/protocol/vectors_hex.inc
"$tool" md | python3 -c '
import sys
doc = open("docs/protocol.md").read()
b, e = "<!-- protocol-vectors begin -->\n", "<!-- protocol-vectors end -->"
i, j = doc.index(b) + len(b), doc.index(e)
open("docs/protocol.md", "w").write(doc[:i] + sys.stdin.read().rstrip() + "\n" + doc[j:])
'
echo "regen-vectors: docs/protocol.md appendix A and tests/protocol/vectors_hex.inc rewritten"
