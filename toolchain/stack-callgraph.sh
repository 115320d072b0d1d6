#!/usr/bin/env bash
# Worst-case stack of the delta-search entries on the Cortex-M7 (call-graph totals, not single
# frames): compiles safety/search/delta_search_instantiate.cpp with the target's flags (from a
# configured target build, toolchain/target-check.sh) plus -fcallgraph-info=su and prints, per
# delta_search overload and scalar, the deepest static path (sum of frames; every frame in this
# TU is static, no indirect calls; libm leaf frames not included).
# Usage: toolchain/stack-callgraph.sh [target-build-dir]  (default build/target-m7; configured by
#        toolchain/target-check.sh or: cmake -S . -B build/target-m7
#        -DCMAKE_TOOLCHAIN_FILE=$PWD/toolchain/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release -DDZ_TARGET_ONLY=ON)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build/target-m7}
FLAGS_MAKE="$BUILD_DIR/safety/CMakeFiles/dz_safety.dir/flags.make"
[ -f "$FLAGS_MAKE" ] || { echo "stack-callgraph: $FLAGS_MAKE missing (configure the target build)" >&2; exit 2; }
OUT="$BUILD_DIR/stack-callgraph"
mkdir -p "$OUT"
FLAGS=$(sed -n 's/^CXX_\(DEFINES\|INCLUDES\|FLAGS\) = //p' "$FLAGS_MAKE" | tr '\n' ' ')
SRC="$PWD/safety/search/delta_search_instantiate.cpp"
# shellcheck disable=SC2086  # word splitting of the flag list is intended
(cd "$OUT" && arm-none-eabi-g++ $FLAGS -fcallgraph-info=su -c "$SRC" -o ds.o)
python3 - "$OUT/ds.ci" <<'PY'
import functools, re, sys
txt = open(sys.argv[1]).read()
nodes, edges = {}, {}
for m in re.finditer(r'node: \{ title: "([^"]*)" label: "([^"]*)"', txt):
    b = re.search(r'\\n(\d+) bytes', m.group(2))
    nodes[m.group(1)] = (int(b.group(1)) if b else 0, m.group(2).split('\\n')[0])
for m in re.finditer(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"', txt):
    edges.setdefault(m.group(1), []).append(m.group(2))
sys.setrecursionlimit(10000)
@functools.lru_cache(None)
def deepest(t):
    return nodes.get(t, (0, t))[0] + max((deepest(c) for c in edges.get(t, [])), default=0)
for t, (own, label) in sorted(nodes.items(), key=lambda kv: kv[1][1]):
    if not label.startswith('dz::DeltaResult<S> dz::delta_search('):
        continue
    scalar = re.search(r'S = (float|double)', label).group(1)
    args = label[label.index('(') + 1:label.index(')')]
    kind = ('product (SafetyParams)' if 'SafetyParams' in args else 'raw') + \
           (', caller workspace' if 'SearchWorkspace' in args else ', workspace on the stack')
    print(f'{deepest(t):7d} B  delta_search<{scalar}>  {kind}')
PY
