#!/usr/bin/env bash
# Target check: cross-compile the certified core (the dz_safety static library: every
# safety/**/*.cpp explicit float and double instantiation) for the Cortex-M7 safety
# co-processor (toolchain/arm-none-eabi.cmake), with the host's safety flags
# (DZ_SAFETY_FLAGS: -Wall -Wextra -Werror -Wshadow -Wconversion -Wdouble-promotion
# -Wsign-conversion -fno-exceptions -fno-rtti, plus dz_safety_headers' -ffp-contract=off).
# Then reports: the size of each object (arm-none-eabi-size) and per scalar; the undefined libm
# symbols, and any double libm function called from a float instantiation (an accidental double
# promotion on the target); float functions executing .f64 instructions; the largest stack
# frames; and a float-only link probe against newlib-nano. See docs/target-build.md.
#
# Usage: toolchain/target-check.sh [build-dir]   (default build/target-m7)
#        BUILD_TYPE=MinSizeRel|Debug|... toolchain/target-check.sh build/target-m7-os   (default Release)
#        JOBS=n (default 2), STACK_TOP=n (stack frames listed, default 12)
# Needs:  apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib   (and libeigen3-dev)
# Exit status: non-zero if configure or build fails (a warning is an error), if a float
# instantiation calls a double libm function, or if the float link probe fails to link or
# contains a double libm function.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build/target-m7}
JOBS=${JOBS:-2}
BUILD_TYPE=${BUILD_TYPE:-Release}

for tool in arm-none-eabi-g++ arm-none-eabi-size arm-none-eabi-nm arm-none-eabi-objdump arm-none-eabi-c++filt; do
  command -v "$tool" >/dev/null || {
    echo "target-check: $tool not found (apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib)" >&2
    exit 2
  }
done

cmake -S . -B "$BUILD_DIR" \
  -DCMAKE_TOOLCHAIN_FILE="$PWD/toolchain/arm-none-eabi.cmake" \
  -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
  -DDZ_TARGET_ONLY=ON
cmake --build "$BUILD_DIR" --target dz_safety -j"$JOBS"

LIB="$BUILD_DIR/safety/libdz_safety.a"
# The archive holds three members named instantiate.cpp.obj: read the objects from the build tree.
mapfile -t OBJS < <(find "$BUILD_DIR/safety/CMakeFiles/dz_safety.dir" -name '*.obj' | sort)
[ -f "$LIB" ] && [ "${#OBJS[@]}" -gt 0 ] || { echo "target-check: no $LIB objects" >&2; exit 1; }
echo
echo "== $LIB: per-object sizes (arm-none-eabi-size, Berkeley format) =="
arm-none-eabi-size -t "${OBJS[@]}" | sed "s|$BUILD_DIR/safety/CMakeFiles/dz_safety.dir/||"
echo
echo "== code bytes per scalar (function symbol sizes; the target runs the float instantiations) =="
for obj in "${OBJS[@]}"; do
  arm-none-eabi-nm -S -C -t d --defined-only "$obj" | awk -v o="${obj#"$BUILD_DIR"/safety/CMakeFiles/dz_safety.dir/}" '
    $3 ~ /^[tTwW]$/ { sz = $2 + 0; $1 = $2 = $3 = ""; if ($0 ~ /float/) f += sz; else if ($0 ~ /double/) d += sz; else x += sz }
    END { printf "%-40s float %7d  double %7d  other %6d\n", o, f, d, x }'
done

# libm entry points: double name, float name = double name + 'f'.
LIBM='acos asin atan atan2 cos sin tan cosh sinh tanh exp exp2 expm1 log log2 log10 log1p pow sqrt cbrt hypot fmod remainder floor ceil trunc round lround lrint nearbyint rint fabs fmin fmax fma copysign frexp ldexp modf nextafter scalbn ilogb logb'
echo
echo "== undefined libm symbols per object (float: *f, double: bare name) =="
status=0
for obj in "${OBJS[@]}"; do
  undef=$(arm-none-eabi-nm -u "$obj" | awk '{print $NF}' | sort -u)
  floats=""; doubles=""
  for f in $LIBM; do
    grep -qx "${f}f" <<<"$undef" && floats="$floats ${f}f"
    grep -qx "$f" <<<"$undef" && doubles="$doubles $f"
  done
  echo "${obj#"$BUILD_DIR"/safety/CMakeFiles/dz_safety.dir/}: float:${floats:- none}  double:${doubles:- none}"
done
echo
echo "== double libm calls reached from float instantiations (symbol -> callers) =="
# Attribute each double call to the function that references it (relocation in that function's
# own section, thanks to -ffunction-sections) and keep those whose demangled name mentions float
# (a float instantiation: dz::f<float>, Matrix<float, ...>, f(float)).
found=0
for obj in "${OBJS[@]}"; do
  while read -r sec sym; do
    fn=$(arm-none-eabi-c++filt <<<"${sec#.text.}")
    case "$fn" in
      *float*) echo "${obj#"$BUILD_DIR"/safety/CMakeFiles/dz_safety.dir/}: $sym <- $fn"; found=1 ;;
    esac
  done < <(arm-none-eabi-objdump -r "$obj" | awk -v libm="$LIBM" '
      BEGIN { n = split(libm, a, " "); for (i = 1; i <= n; i++) d[a[i]] = 1 }
      /^RELOCATION RECORDS FOR \[/ { sec = $4; gsub(/[\[\]:]/, "", sec) }
      NF >= 3 && ($3 in d) && sec ~ /^\.text\./ { print sec, $3 }' | sort -u)
done
if [ "$found" = 0 ]; then echo "none"; else status=1; fi
echo
echo "== float instantiations executing double-precision (.f64) instructions (count, function) =="
# Information, not a failure: an explicit conversion from double data (e.g. a preset table) is a
# vcvt.f32.f64 by design; anything else here is double arithmetic inside float code.
f64=0
for obj in "${OBJS[@]}"; do
  while read -r count sec; do
    fn=$(arm-none-eabi-c++filt <<<"${sec#.text.}")
    case "$fn" in
      *float*)
        kinds=$(arm-none-eabi-objdump -d --no-show-raw-insn -j "$sec" "$obj" | awk '/\.f64/ {print $2}' | sort | uniq -c | awk '{printf " %s x%s", $2, $1}')
        echo "${obj#"$BUILD_DIR"/safety/CMakeFiles/dz_safety.dir/}: $count <- $(cut -c1-140 <<<"$fn") [$kinds ]"; f64=1 ;;
    esac
  done < <(arm-none-eabi-objdump -d --no-show-raw-insn "$obj" | awk '
      /^Disassembly of section/ { sec = $4; sub(/:$/, "", sec); next }
      /\.f64/ { n[sec]++ }
      END { for (s in n) print n[s], s }' | sort -k2)
done
[ "$f64" = 0 ] && echo "none"
echo
echo "== largest stack frames (-fstack-usage, per function, bytes; not call-graph totals) =="
# .su line: <file>:<line>:<col>:<function>\t<bytes>\t<kind>
find "$BUILD_DIR/safety/CMakeFiles/dz_safety.dir" -name '*.su' -exec cat {} + |
  sed -E 's|^([^:]*):([0-9]+):[0-9]+:(.*)\t([0-9]+)\t(.*)$|\4\t\5\t\1:\2\t\3|' |
  sort -t$'\t' -k1,1rn | awk -v n="${STACK_TOP:-12}" 'NR <= n' |
  while IFS=$'\t' read -r bytes kind loc fn; do
    printf '%8s %-8s %-40s %s\n' "$bytes" "$kind" "${loc#"$PWD"/}" "$(sed -E 's/\(.*\)( const)?//' <<<"$fn" | cut -c1-170)"
  done
echo
echo "== link probe: float-only entry point (make_preset, ObstacleSet::add_sphere, delta_search) =="
# Links the library's float instantiations against newlib-nano with --gc-sections: proves every
# undefined symbol resolves for this multilib and measures what a float firmware pays. No
# start-up code, no linker script (the entry symbol only roots the garbage collection).
PROBE_DIR="$BUILD_DIR/link-probe"
mkdir -p "$PROBE_DIR"
cat >"$PROBE_DIR/link_probe.cpp" <<'PROBE'
// Generated by toolchain/target-check.sh: float-only "firmware" using the certified core.
#include "safety/kinematics/presets.hpp"
#include "safety/search/delta_search.hpp"

// Use the library's explicit float instantiations (no implicit instantiation in this TU).
namespace dz {
extern template Status make_preset<float>(Preset, DhChain<float, kMaxJoints>&);
extern template class ObstacleSet<float>;
extern template DeltaResult<float> delta_search<float, kMaxJoints>(
    const DhChain<float, kMaxJoints>&, const JointVector<float, kMaxJoints>&,
    const JointVector<float, kMaxJoints>&, const ObstacleSet<float>&, const SearchConfig<float>&);
}  // namespace dz

namespace {
dz::ObstacleSet<float> g_obstacles;  // static storage (obstacle_set.hpp: not on the stack)
dz::DhChain<float, dz::kMaxJoints> g_chain;
}  // namespace
volatile float g_in[2 * dz::kMaxJoints + 4];
volatile float g_delta;
volatile int g_status;

extern "C" void dz_probe_entry() {
  g_status = static_cast<int>(dz::make_preset<float>(dz::Preset::ComauSmartSix, g_chain));
  dz::JointVector<float, dz::kMaxJoints> q, qd;
  for (std::size_t i = 0; i < dz::kMaxJoints; ++i) {  // bound: kMaxJoints
    q[static_cast<Eigen::Index>(i)] = g_in[i];
    qd[static_cast<Eigen::Index>(i)] = g_in[dz::kMaxJoints + i];
  }
  const float x = g_in[2 * dz::kMaxJoints], y = g_in[2 * dz::kMaxJoints + 1];
  const float z = g_in[2 * dz::kMaxJoints + 2], r0 = g_in[2 * dz::kMaxJoints + 3];
  if (g_obstacles.add_sphere(dz::Vec3<float>(x, y, z), r0) != dz::Status::Ok) {
    g_status = -1;
    return;
  }
  const dz::SearchConfig<float> cfg{};
  const dz::DeltaResult<float> r =
      dz::delta_search<float, dz::kMaxJoints>(g_chain, q, qd, g_obstacles, cfg);
  g_status = static_cast<int>(r.status);
  g_delta = r.delta;
}
PROBE
FLAGS_MAKE="$BUILD_DIR/safety/CMakeFiles/dz_safety.dir/flags.make"
# shellcheck disable=SC2046  # word splitting of the flag list is intended
arm-none-eabi-g++ $(sed -n 's/^CXX_\(DEFINES\|INCLUDES\|FLAGS\) = //p' "$FLAGS_MAKE") \
  -c "$PROBE_DIR/link_probe.cpp" -o "$PROBE_DIR/link_probe.o"
arm-none-eabi-g++ -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb \
  --specs=nano.specs --specs=nosys.specs -nostartfiles -Wl,-e,dz_probe_entry -Wl,--gc-sections \
  -Wl,-Map,"$PROBE_DIR/probe.map" "$PROBE_DIR/link_probe.o" "$LIB" -o "$PROBE_DIR/probe.elf"
arm-none-eabi-size "$PROBE_DIR/probe.elf"
echo "kept library functions (not dz::, bytes):"
arm-none-eabi-nm -S -t d "$PROBE_DIR/probe.elf" | awk '$3 ~ /^[tTwW]$/ && $4 !~ /^(_Z|dz_probe|_GLOBAL_)/ {printf " %s(%d)", $4, $2 + 0} END {print ""}'
for f in $LIBM; do
  if arm-none-eabi-nm "$PROBE_DIR/probe.elf" | awk '{print $NF}' | grep -qx "$f"; then
    echo "target-check: double libm function $f linked into the float probe" >&2; status=1
  fi
done
echo
if [ "$status" = 0 ]; then
  echo "target-check ($BUILD_TYPE): dz_safety builds for cortex-m7 (fpv5-d16, hard float) warning-free; no double libm call from a float instantiation."
else
  echo "target-check ($BUILD_TYPE): FAILED: double libm calls from float instantiations (listed above)." >&2
fi
exit $status
