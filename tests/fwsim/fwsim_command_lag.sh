#!/usr/bin/env bash
# An obeying robot that reacts late, but within its reaction time T_r (10 ms in host.cfg), must
# not trip a monitor (docs/firmware.md "Monitors", reaction_cycles): dz fw-sim with SpeedCommands
# reaching the robot emulator 2, 6 and 10 ms late, each with and without a robot-link loss at
# 1.29 s (the robot restarts elsewhere on its path and meets the reach as a new vision frame drops
# delta from 1 to 0.28 in one cycle, while the robot still moves at delta 1). Each run: zero
# referee violations, and no stop cause but human_in_zone (actual_zone only beside it) and, in
# the loss runs, robot_watchdog. Before the fix, lag 8-10 ms with the loss raised actual_zone alone.
#   fwsim_command_lag.sh DZ CONFIG
set -euo pipefail
DZ=$1 CFG=$2
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fail=0
for lag in 0.002 0.006 0.010; do
  for loss in no yes; do
    extra=()
    [ "$loss" = yes ] && extra=(--fault robot:loss --fault-at 1.29 --fault-for 0.03)
    out="$W/$lag-$loss"
    "$DZ" fw-sim --config "$CFG" --seconds 7 --command-lag "$lag" "${extra[@]}" --out "$out" > "$out.log"
    grep -q "fw-sim: summary .*violations=0 " "$out.log" || { echo "FAIL lag=$lag loss=$loss: violations"; fail=1; }
    grep -q "causes=human_in_zone" "$out.log" || { echo "FAIL lag=$lag loss=$loss: no stop for the human"; fail=1; }
    bad=$(grep -o "causes=[a-z_,]*" "$out.log" | sed 's/causes=//' | while IFS= read -r cs; do
      for c in ${cs//,/ }; do
        case "$c" in
          none|human_in_zone) ;;
          robot_watchdog) [ "$loss" = yes ] || echo "$c" ;;
          actual_zone) [[ ",$cs," == *",human_in_zone,"* ]] || echo "$c(alone)" ;;
          *) echo "$c" ;;
        esac
      done
    done | sort -u | tr '\n' ' ')
    [ -z "$bad" ] || { echo "FAIL lag=$lag loss=$loss: stop causes $bad"; grep "causes=" "$out.log"; fail=1; }
    echo "lag=$lag loss=$loss: $(grep -c 'state ' "$out.log") state lines, causes ok=$([ -z "$bad" ] && echo yes || echo no)"
  done
done
[ "$fail" -eq 0 ] && echo "fw-sim: an obeying robot lagging up to T_r trips no monitor"
exit "$fail"
