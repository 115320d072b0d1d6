#!/usr/bin/env bash
# CI test of the campaign workflow through GNU parallel (docs/sim-output.md): a small part2
# campaign run unsharded and as 3 shards under `parallel`, merged with `dz sim merge`; every CSV,
# summary.json and report.md must be byte-identical. Then the error contract: a bad option or
# input gives one line on stderr and exit 2, and no output folder that looks complete.
# usage: campaign_parallel.sh DZ_BINARY      (exit 77 = skipped: GNU parallel not installed)
set -u
dz="$1"
command -v parallel >/dev/null 2>&1 || { echo "SKIP: GNU parallel not installed"; exit 77; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
common=(part2 --runs 7 --seed 5 --set qmc_points=2000 --no-plots --quiet)

"$dz" sim "${common[@]}" --out "$tmp/full" || fail "unsharded run"
parallel --halt now,fail=1 -j 2 "$dz" sim "${common[@]}" --shard {}/3 --out "$tmp/shard{}" ::: 1 2 3 \
  || fail "sharded runs under GNU parallel"
"$dz" sim merge "$tmp"/shard1 "$tmp"/shard2 "$tmp"/shard3 --out "$tmp/merged" --no-plots || fail "merge"
n=0
for f in "$tmp"/full/*.csv "$tmp"/full/summary.json "$tmp"/full/report.md "$tmp"/full/campaign.json; do
  cmp "$f" "$tmp/merged/$(basename "$f")" || fail "merged $(basename "$f") differs from the unsharded run"
  n=$((n + 1))
done
[ "$n" -ge 5 ] || fail "only $n files compared"
echo "merge of 3 shards byte-identical to the unsharded run ($n files)"

# Error contract: exit 2, exactly one stderr line, nothing left that looks complete.
expect_usage_error() {
  local out="$1"; shift
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc (want 2): $*"
  [ "$(wc -l <"$tmp/stderr")" -eq 1 ] || fail "stderr is not one line: $(cat "$tmp/stderr")"
  grep -q '^dz: error: ' "$tmp/stderr" || fail "stderr: $(cat "$tmp/stderr")"
  [ ! -e "$out" ] || fail "$out was left behind"
  ls "$tmp" | grep -q '\.partial-' && fail "a .partial folder was left behind"
  return 0
}
expect_usage_error "$tmp/e1" "$dz" sim part2 --runs x --out "$tmp/e1"
expect_usage_error "$tmp/e2" "$dz" sim part2 --shard 4/3 --out "$tmp/e2"
expect_usage_error "$tmp/e3" "$dz" sim part2 --bogus --out "$tmp/e3"
expect_usage_error "$tmp/e4" "$dz" sim part2 --set qmc_pointz=3 --out "$tmp/e4"
expect_usage_error "$tmp/e5" "$dz" sim merge "$tmp/shard1" "$tmp/shard3" --out "$tmp/e5"
expect_usage_error "$tmp/e6" "$dz" sim merge "$tmp/missing" --out "$tmp/e6"
expect_usage_error "$tmp/e7" "$dz" sim part7 --out "$tmp/e7"
echo "error contract holds (7 cases)"
