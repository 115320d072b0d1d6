#!/usr/bin/env python3
"""Sample-by-sample comparison of two robot-emulator traces (docs/firmware.md "System tests",
"Profile against the deterministic reference"):

  profile_compare.py SYSTEM.robot.csv REFERENCE.robot.csv [--band D] [--edge S] [--shift S]
                     [--min-match F] [--max-gap S] [--from S] [--to S]

SYSTEM is a three-process run's trace (`dz robot-emu --trace`, wall clock), REFERENCE the same
scenario from `dz fw-sim` (fw-sim.robot.csv, virtual time: the same firmware, codecs, receivers
and emulator models, no scheduling). Both have the columns t,rx,delta,stop,...,s,... The profile
compared is s, the speed scaling the robot applied. Method:
  1. time base: all three processes share scenario time (--epoch-us), so the human is at the
     same place at the same t in both runs and no shift is applied (--shift S moves the system's
     time by S if needed). The host's start-up delays the system's first RUN (first sample with
     s > 0): the comparison starts at that time + edge, and the delay is reported;
  2. tube: a reference sample at t matches when some system sample within [t - edge, t + edge]
     (shifted time) has |s_sys - s_ref| <= band; a late or early edge by up to `edge` seconds
     therefore still matches;
  3. verdict: the fraction of matching reference samples >= min-match and no run of
     non-matching samples longer than max-gap seconds.
Prints one line of figures; exit 0 on pass, 1 on fail, 2 on a usage or file error.
Importable: compare(sys_rows, ref_rows, **tol) -> dict, and check_run(...) below, which the
system test's clean run calls: it makes the reference for one system run with `dz fw-sim`,
started as late as the system run started (the frames withheld until then: a vision loss window
from t = 0, so that RUN is reached at the same time), and compares up to the system's first stop
for a link cause (a late wake-up of this shared host: the wall-clock artefact the system test
tolerates and counts apart; after it the two closed loops follow different histories)."""
import bisect, csv, os, re, subprocess, sys

DEFAULTS = dict(band=0.05, edge=0.15, shift=0.0, min_match=0.97, max_gap=0.5, t_from=0.0, t_to=1e9)

def load(path):
    with open(path) as f:
        return [(float(r["t"]), float(r["s"]), float(r.get("tau") or "nan")) for r in csv.DictReader(f)]

def first_motion(rows):
    return next((r[0] for r in rows if r[1] > 0 and r[0] >= 0), None)

def compare(sys_rows, ref_rows, band, edge, shift, min_match, max_gap, t_from, t_to):
    t0s, t0r = first_motion(sys_rows), first_motion(ref_rows)
    if t0s is not None:
        t_from = max(t_from, t0s - shift + edge)
    ts = [r[0] - shift for r in sys_rows]
    ss = [r[1] for r in sys_rows]
    n = match = 0
    worst_gap = gap = 0.0
    last_t = None
    for t, s, _ in ref_rows:
        if t < t_from or t > t_to or t > ts[-1] or t < ts[0]:
            continue
        lo, hi = bisect.bisect_left(ts, t - edge), bisect.bisect_right(ts, t + edge)
        ok = any(abs(ss[i] - s) <= band for i in range(lo, hi))
        n += 1
        if ok:
            match += 1
            gap = 0.0
        else:
            gap += (t - last_t) if last_t is not None else 0.0
            worst_gap = max(worst_gap, gap)
        last_t = t
    frac = match / n if n else 0.0
    return dict(shift=shift, samples=n, match=frac, worst_gap=worst_gap, t_from=t_from,
                first_motion_sys=t0s, first_motion_ref=t0r, tau_sys=sys_rows[-1][2], tau_ref=ref_rows[-1][2],
                ok=n > 0 and frac >= min_match and worst_gap <= max_gap)

def text(r):
    if "error" in r:
        return "profile: " + r["error"]
    return ("profile: from=%.3f s to=%s samples=%d match=%.4f worst_gap=%.3f s first_motion sys=%s ref=%s "
            "tau sys=%.3f ref=%.3f %s" %
            (r["t_from"], "end" if r.get("to") is None else "%.3f s (link stop)" % r["to"], r["samples"], r["match"], r["worst_gap"], r["first_motion_sys"], r["first_motion_ref"],
             r["tau_sys"], r["tau_ref"], "PASS" if r["ok"] else "FAIL"))

NOMINAL_FIRST_MOTION = 0.522  # s: dz fw-sim's first motion with tests/system/host.cfg and no delay
LINK_CAUSES = r"causes=[a-z_,]*(?:robot_watchdog|vision_stale|sequence_gap)"

def first_link_stop(fw_log):
    """Scenario time of dzfw's first stop line naming a link cause after the first RUN, or None."""
    after = fw_log.split(" -> RUN ", 1)
    if len(after) < 2:
        return None
    m = re.search(r"t=([-0-9.]+) state [A-Z_]+ -> [A-Z_]+ " + LINK_CAUSES, after[1])
    return float(m.group(1)) if m else None

def check_run(dz, cfg, seconds, sys_trace, fw_log, out_dir, tol=None):
    """The reference run for one system run and the comparison (dict of compare() + 'to')."""
    tol = dict(tol or DEFAULTS)
    rows = load(sys_trace)
    t0 = first_motion(rows)
    delay = max(0.0, (t0 or NOMINAL_FIRST_MOTION) - NOMINAL_FIRST_MOTION - 0.002)
    stop = first_link_stop(fw_log)
    if stop is not None:  # nothing after the link stop is compared: simulate up to it only
        seconds = min(seconds, max(1.0, stop + 0.5))
    cmd = [dz, "fw-sim", "--config", cfg, "--seconds", "%.3f" % seconds, "--out", out_dir]
    if delay > 0.002:
        cmd += ["--fault", "vision:loss", "--fault-at", "0", "--fault-for", "%.3f" % delay]
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, timeout=120).returncode
    if rc != 0:
        return dict(ok=False, error=f"dz fw-sim exit {rc} ({' '.join(cmd)})")
    if stop is not None:
        tol["t_to"] = min(tol["t_to"], stop)
    r = compare(rows, load(os.path.join(out_dir, "fw-sim.robot.csv")), **tol)
    r["to"] = tol["t_to"] if stop is not None else None
    return r

def main(argv):
    if len(argv) < 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    tol = dict(DEFAULTS)
    names = {"--band": "band", "--edge": "edge", "--shift": "shift", "--min-match": "min_match",
             "--max-gap": "max_gap", "--from": "t_from", "--to": "t_to"}
    rest = argv[2:]
    try:
        for k, v in zip(rest[::2], rest[1::2]):
            tol[names[k]] = float(v)
        r = compare(load(argv[0]), load(argv[1]), **tol)
    except (KeyError, ValueError, OSError) as e:
        print(f"profile_compare: {e}", file=sys.stderr)
        return 2
    print(text(r))
    return 0 if r["ok"] else 1

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
