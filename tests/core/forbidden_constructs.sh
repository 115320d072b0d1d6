#!/usr/bin/env bash
# Static rule check of the certified code (safety/, firmware/, hal/api/, tests/vectors/, tests/replay/): no heap, no exceptions, no RTTI,
# no dynamic Eigen, no host-only headers, no unbounded loop idioms. Comment lines are ignored.
# Exit 1 with the offending lines if any rule is broken.
set -u
root="${1:?usage: forbidden_constructs.sh ROOT}"
cd "$root" || exit 2
dirs=""
for d in safety firmware hal/api tests/vectors tests/replay; do [ -d "$d" ] && dirs="$dirs $d"; done
pattern='(\bnew\s+[A-Za-z_(]|\bmalloc\s*\(|\bcalloc\s*\(|\brealloc\s*\(|\bfree\s*\(|std::(vector|string|function|map|unordered_map|list|deque|shared_ptr|make_shared|unique_ptr|make_unique|thread|cout|cerr)\b|\bthrow\b|\btry\s*\{|\bcatch\s*\(|dynamic_cast|typeid|Eigen::(MatrixX|VectorX|ArrayX|Dynamic)|Eigen::Dynamic|\bwhile\s*\(\s*(true|1)\s*\)|for\s*\(\s*;\s*;\s*\)|#\s*include\s*<(vector|string|functional|fstream|iostream|sstream|thread|mutex|chrono|map|unordered_map|list|deque|memory|nlohmann/json.hpp|ccd/ccd.h)>|\bgoto\b)'
hits=$(grep -rnP --include='*.hpp' --include='*.h' --include='*.cpp' "$pattern" $dirs 2>/dev/null \
  | grep -vP '^[^:]+:[0-9]+:\s*//' )
if [ -n "$hits" ]; then
  echo "forbidden constructs in certified code:"
  echo "$hits"
  exit 1
fi
n=$(find $dirs -name '*.hpp' -o -name '*.cpp' | wc -l)
echo "forbidden-construct check: $n files clean"
