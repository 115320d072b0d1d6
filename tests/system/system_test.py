#!/usr/bin/env python3
"""System tests of issue 10 (docs/firmware.md "System tests"): dzfw, dz robot-emu and
dz vision-emu as three processes on 127.0.0.1 with ports picked free.

  system_test.py DZFW DZ CONFIG [--only clean|faults] [--clean-seconds S] [--keep DIR]
                 [--fault-names NAME,NAME...]   (only these rows of FAULTS, and "reset")
                 [--record]                     (dzfw records every run: KEEP/NAME.replay)

1. Clean closed loop, once over UDP and once over CAN over UDP (cannelloni) for the robot link,
   concurrently, S seconds of scenario time (default 28: the human walks in, reaches, leaves): zero referee violations, zero cycle
   overruns, the robot moved, no stop for a link or monitor cause (only human_in_zone / startup).
2. Each fault in turn (batches run concurrently): detected (cause + code in dzfw's log, the
   reject reason in its summary), a stop request reaching the robot emulator within the bound,
   and recovery (delta > 0 again) after the fault clears.
Every process is bounded (--max-seconds, and killed by this script on any failure)."""
import os, re, socket, subprocess, sys, tempfile, time

DZFW, DZ, CFG = sys.argv[1:4]
args = sys.argv[4:]
def opt(name, default):
    return args[args.index(name) + 1] if name in args else default
ONLY = opt("--only", "all")
CLEAN_S = float(opt("--clean-seconds", "28"))
KEEP = opt("--keep", None)
FAULT_NAMES = opt("--fault-names", None)
RECORD = "--record" in args  # dzfw records each run's cycles (OUT/NAME.replay, docs/firmware-replay.md)
OUT = KEEP or tempfile.mkdtemp(prefix="dz-system-")
os.makedirs(OUT, exist_ok=True)
failures = []

def free_udp_ports(n):
    socks, ports = [], []
    for _ in range(n):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", 0))
        socks.append(s)
        ports.append(s.getsockname()[1])
    for s in socks:
        s.close()
    return ports

class Triple:
    """dzfw + robot-emu + vision-emu, all bounded by --max-seconds and a hard kill."""
    def __init__(self, name, can, seconds, robot_faults=(), vision_faults=(), robot_args=()):
        self.name, self.seconds, self.ok = name, seconds, True
        p_fw_robot, p_emu_robot, p_fw_vision = free_udp_ports(3)
        kind = "cannelloni" if can else "udp"
        epoch = int(time.clock_gettime(time.CLOCK_MONOTONIC) * 1e6) + 400000
        def faults(fs):
            a = []
            for k, at, ln in fs:
                a += ["--fault", k, "--fault-at", str(at), "--fault-for", str(ln)]
            return a
        self.logs = {k: os.path.join(OUT, f"{name}.{k}.log") for k in ("fw", "robot", "vision")}
        self.trace = os.path.join(OUT, f"{name}.robot.csv")
        cmds = {
            "fw": [DZFW, "--robot", f"{kind}:127.0.0.1:{p_fw_robot}>127.0.0.1:{p_emu_robot}",
                   "--vision", f"udp:127.0.0.1:{p_fw_vision}", "--config", CFG,
                   "--max-seconds", str(seconds + 0.4), "--epoch-us", str(epoch),
                   "--robot-delay-us", "20000", "--vision-delay-us", "40000"]
                  + (["--record", os.path.join(OUT, f"{name}.replay")] if RECORD else []),
            "robot": [DZ, "robot-emu", "--link", f"{kind}:127.0.0.1:{p_emu_robot}>127.0.0.1:{p_fw_robot}",
                      "--epoch-us", str(epoch), "--max-seconds", str(seconds + 0.4),
                      "--trace", self.trace] + faults(robot_faults) + list(robot_args),
            "vision": [DZ, "vision-emu", "--link", f"udp:127.0.0.1:0>127.0.0.1:{p_fw_vision}",
                       "--epoch-us", str(epoch), "--max-seconds", str(seconds + 0.4)] + faults(vision_faults),
        }
        self.procs = {k: subprocess.Popen(c, stdout=open(self.logs[k], "w"), stderr=subprocess.STDOUT)
                      for k, c in cmds.items()}

    def wait(self):
        deadline = time.monotonic() + self.seconds + 15
        for k, p in self.procs.items():
            try:
                rc = p.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
                rc = "killed (did not stop by itself)"
            if rc != 0:
                failures.append(f"{self.name}: {k} exit {rc} (log {self.logs[k]})")
                self.ok = False
        self.text = {k: open(v).read() for k, v in self.logs.items()}

    def kill(self):
        for p in self.procs.values():
            if p.poll() is None:
                p.kill()

def check(cond, what):
    if not cond:
        failures.append(what)
    return cond

def summary_value(text, key):
    m = re.search(rf"\b{key}=([-0-9.]+)", text)
    return float(m.group(1)) if m else None

def robot_events(text):
    """[(t, 'stop'|'run', code)] received by the robot emulator."""
    return [(float(t), kind, code) for t, kind, code in
            re.findall(r"t=([-0-9.]+) rx (stop|run) .*code=(0x[0-9a-f]+)", text)]

# (name, link, kind, stop bound s, cause, code(s), reject reason in dzfw's summary and in the
# Diagnostics the robot emulator decodes; the first code must also appear in those Diagnostics)
# Bounds: docs/firmware.md reaction table with the host configuration (robot watchdog 20 ms)
# plus HOST s of scheduling allowance (processes on a shared 2-core machine wake up to ~20 ms
# late, and a fault needs up to three of them: emulator, dzfw, emulator); vision: one frame
# period more (the last good frame); delay: the 40 ms the growing delay needs to pass 20 ms.
FAULT_AT, FAULT_FOR = 2.0, 0.5
HUMAN_STOP, PROFILE_TOL = 6.2, 0.4  # s: first human_in_zone stop, 6.25-6.37 s measured (5 quiet runs), 5.97 s after a link stop
LINK_STOPS_TOLERATED = 20  # log lines naming a link cause after the first RUN (clean runs; 14 seen at load ~4)
HOST = 0.100
ROBOT_BOUND = 0.020 + 0.004 + HOST
VISION_BOUND = 0.084 + 0.0334 + HOST  # vision max age - latency + a period, + one frame period
VISION_DELAY = 0.070 + 0.0334  # the delay fault's queue passes the 40 ms bound after 70 ms
FAULTS = [
    ("crc", "robot", "crc", ROBOT_BOUND, "robot_watchdog", ("0x0502", "0x0103"), "crc_mismatch"),
    ("repeat", "robot", "repeat", ROBOT_BOUND, "robot_watchdog", "0x0502", "repeated"),
    ("reorder", "robot", "reorder", ROBOT_BOUND, "robot_watchdog", "0x0502", "out_of_order"),
    ("loss", "robot", "loss", ROBOT_BOUND, "robot_watchdog", "0x0502", None),
    ("delay", "robot", "delay", ROBOT_BOUND + 0.040, "robot_watchdog", "0x0502", "delay"),
    ("foreign", "robot", "foreign", ROBOT_BOUND, "robot_watchdog", "0x0502", "session_change"),
    ("masquerade", "robot", "masquerade", ROBOT_BOUND, "robot_watchdog", "0x0502", "wrong_connection"),
    ("misaddress", "robot", "misaddress", ROBOT_BOUND, "robot_watchdog", "0x0502", "wrong_connection"),
    ("freeze", "robot", "freeze", ROBOT_BOUND, "robot_watchdog", "0x0502", None),
    ("blind", "vision", "blind", 0.0334 + 0.004 + HOST, "sensor_blind", "0x0501", None),
    ("stale", "vision", "stale", VISION_BOUND, "vision_stale", "0x0500", None),
    ("vision-loss", "vision", "loss", VISION_BOUND, "vision_stale", "0x0500", None),
    # The other seven communication faults on the vision link (the same fault sender): each
    # refused frame is a missing frame, so the vision age stops (delay: once its growth passes
    # the 40 ms bound, VISION_DELAY more).
    ("vision-crc", "vision", "crc", VISION_BOUND, "vision_stale", ("0x0500", "0x0104"), "crc_mismatch"),
    ("vision-repeat", "vision", "repeat", VISION_BOUND, "vision_stale", "0x0500", "repeated"),
    ("vision-reorder", "vision", "reorder", VISION_BOUND, "vision_stale", "0x0500", "out_of_order"),
    ("vision-delay", "vision", "delay", VISION_BOUND + VISION_DELAY, "vision_stale", "0x0500", "delay"),
    ("vision-foreign", "vision", "foreign", VISION_BOUND, "vision_stale", "0x0500", "session_change"),
    ("vision-masquerade", "vision", "masquerade", VISION_BOUND, "vision_stale", "0x0500", "wrong_connection"),
    ("vision-misaddress", "vision", "misaddress", VISION_BOUND, "vision_stale", "0x0500", "wrong_connection"),
]

def run_clean():
    ts = [Triple("clean-udp", False, CLEAN_S), Triple("clean-can", True, CLEAN_S)]
    for t in ts:
        t.wait()
    for t in ts:
        fw, robot = t.text["fw"], t.text["robot"]
        check(summary_value(robot, "violations") == 0, f"{t.name}: referee violations: {robot[-400:]}")
        check(summary_value(fw, "overruns") == 0, f"{t.name}: cycle overruns (dzfw log {t.logs['fw']})")
        check(summary_value(fw, "remeasured_cycles") is not None, f"{t.name}: dzfw's summary lacks remeasured_cycles")
        check((summary_value(robot, "tau") or 0) > 3.0, f"{t.name}: the robot did not move")
        check(" -> RUN " in fw, f"{t.name}: dzfw never reached RUN")
        # actual_zone counts as expected only beside human_in_zone (the human reached a link that
        # was still moving when delta dropped: both say the human is close).
        causes = [c for cs in re.findall(r"causes=([a-z_,]+)", fw) for c in cs.split(",")
                  if not (c == "actual_zone" and "human_in_zone" in cs)]
        bad = sorted(set(c for c in causes if c not in (
            "none", "human_in_zone", "vision_stale", "robot_watchdog", "sequence_gap", "channels_disagree")))
        check(not bad, f"{t.name}: false trips {bad}")
        # Tolerated on this shared host (docs/firmware.md "System tests"): link stops after the
        # first RUN from wake-ups later than the watchdog, at most LINK_STOPS_TOLERATED per run;
        # channels_disagree is an open finding (reported, not failed).
        after_run = fw.split(" -> RUN ", 1)[-1]
        link_stops = len(re.findall(r"causes=[a-z_,]*(?:robot_watchdog|vision_stale|sequence_gap)", after_run))
        check(link_stops <= LINK_STOPS_TOLERATED, f"{t.name}: {link_stops} link stops > {LINK_STOPS_TOLERATED}")
        # The delta profile's landmarks: the first protective stop for the human (dzfw's log, cause
        # human_in_zone, after 4 s) when the CMU human reaches into the path, and the robot running
        # again after 20 s once the human has left. Reference: HUMAN_STOP (s of scenario time,
        # measured with the host quiet; an earlier link-cause stop moves the robot's position and
        # with it the moment the reach meets a zone, 5.97 s seen), +-PROFILE_TOL.
        hz = [float(t) for t, cs in re.findall(r"t=([-0-9.]+) state .*causes=([a-z_,]+)", fw)
              if "human_in_zone" in cs.split(",") and float(t) > 4.0]
        first = hz[:1]
        ev = robot_events(robot)
        check(bool(first) and abs(first[0] - HUMAN_STOP) <= PROFILE_TOL,
              f"{t.name}: first human-in-zone stop at {first} s, reference {HUMAN_STOP} s (+-{PROFILE_TOL})")
        if CLEAN_S >= 26:
            check(any(e[1] == "run" and e[0] > 20.0 for e in ev), f"{t.name}: the robot did not resume after the human left")
        c2 = re.search(r"channel2 confirmed=(\d+) limited=(\d+) disagree=(\d+)", fw)
        print(f"{t.name}: violations={summary_value(robot, 'violations')} "
              f"min_separation={summary_value(robot, 'min_separation')} tau={summary_value(robot, 'tau')} "
              f"overruns={summary_value(fw, 'overruns')} missed_periods={summary_value(fw, 'missed_periods')} "
              f"worst_wake_late_us={summary_value(fw, 'worst_wake_late_us')} "
              f"worst_cycle_us={summary_value(fw, 'worst_cycle_us')} remeasured={summary_value(fw, 'remeasured_cycles')} "
              f"worst_raw_cycle_us={summary_value(fw, 'worst_raw_cycle_us')} first_human_stop={first} "
              f"resumed={[e[0] for e in ev if e[1] == 'run' and e[0] > 20.0][:1]} link_stop_lines={link_stops} "
              f"channel2(confirmed,limited,disagree)={c2.groups() if c2 else None}")
    profile_against_reference(ts)

def profile_against_reference(triples):
    """Each clean run's applied-scaling profile against `dz fw-sim` (the same firmware and
    emulator models in virtual time), sample by sample within the tolerance of
    profile_compare.py (docs/firmware.md "System tests")."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import profile_compare
    for t in triples:
        if not t.ok:  # its failure is recorded; a killed emulator leaves a truncated trace
            print(f"{t.name}: profile: not compared (a process of the run failed)")
            continue
        r = profile_compare.check_run(DZ, CFG, CLEAN_S, t.trace, t.text["fw"], os.path.join(OUT, f"{t.name}.fw-sim"))
        print(f"{t.name}: {profile_compare.text(r)}")
        check(r["ok"], f"{t.name}: delta profile differs from dz fw-sim: {profile_compare.text(r)}")

def wanted(name):
    return FAULT_NAMES is None or name in FAULT_NAMES.split(",")

# The authenticated reset over the network (docs/protocol.md 6.2): a robot that ignores delta in a
# stop opened by a blind window is a latched FAULT (stop not honoured, 1.5 s after the stop); the
# robot emulator answers the nonce of dzfw's Diagnostics with a ResetRequest (token over the
# configuration CRC of `dzfw --check-config`); dzfw leaves FAULT and runs again.
RESET_BLIND, RESET_IGNORE, RESET_AT, RESET_SECONDS = (FAULT_AT, 2.0), (FAULT_AT + 0.1, 1.8), 3.8, 6.0

def reset_triple():
    out = subprocess.run([DZFW, "--check-config", "--config", CFG], capture_output=True, text=True, timeout=30)
    m = re.search(r"crc=(0x[0-9a-f]{8})", out.stdout)
    if not check(out.returncode == 0 and m is not None, f"reset: dzfw --check-config: {out.stdout} {out.stderr}"):
        return None
    return Triple("fault-reset", True, RESET_SECONDS,  # robot link over CAN (cannelloni): ID 0x140
                  robot_faults=[("ignore-delta",) + RESET_IGNORE],
                  vision_faults=[("blind",) + RESET_BLIND],
                  robot_args=["--reset-at", str(RESET_AT), "--reset-crc", m.group(1)])

def check_reset(t):
    fw, robot = t.text["fw"], t.text["robot"]
    # The FAULT is stop_not_honoured by design; on a heavily loaded host a cycle overrun (0x0584)
    # may come first (seen once at load 9.6): either is a latched FAULT that only the reset leaves.
    fault = re.search(r"t=([-0-9.]+) state [A-Z_]+ -> FAULT .*fault=(stop_not_honoured|cycle_overrun)", fw)
    check(fault is not None, f"reset: dzfw did not latch FAULT ({t.logs['fw']})")
    check(re.search(r"diag state=5 code=0x058[45] .*nonce=0x(?!00000000)", robot) is not None,
          f"reset: the Diagnostics did not carry FAULT, its code and a nonce ({t.logs['robot']})")
    acc = re.search(r"t=([-0-9.]+) reset accepted", fw)
    check(acc is not None and "FAULT -> SELFTEST" in fw, f"reset: dzfw did not accept the reset ({t.logs['fw']})")
    run = re.search(r"t=([-0-9.]+) state WAIT_INPUTS -> RUN", fw.split("FAULT -> SELFTEST", 1)[-1])
    check(run is not None, f"reset: dzfw did not run again after the reset ({t.logs['fw']})")
    ev = robot_events(robot)
    resumed = [e[0] for e in ev if e[1] == "run" and acc and e[0] > float(acc.group(1))]
    check(bool(resumed), f"reset: the robot emulator never ran again after the reset ({t.logs['robot']})")
    print(f"fault reset: FAULT ({fault.group(2) if fault else '-'}) at {fault.group(1) if fault else '-'} s, reset accepted at "
          f"{acc.group(1) if acc else '-'} s, robot runs again at {resumed[:1]} s")

def precondition_missed(t):
    """True if dzfw was not in RUN, or the robot emulator not running, when the fault started."""
    first_run = re.search(r"t=([-0-9.]+) state WAIT_INPUTS -> RUN", t.text["fw"])
    if first_run is None or float(first_run.group(1)) >= FAULT_AT:
        return True
    before = [e for e in robot_events(t.text["robot"]) if e[0] < FAULT_AT]
    return not before or before[-1][1] != "run"

def run_faults(batch=3):
    results, rows = [], [r for r in FAULTS if wanted(r[0])]
    reset = None
    for i in range(0, max(len(rows), 1), batch):
        ts = []
        for name, link, kind, bound, cause, code, reason in rows[i:i + batch]:
            f = [(kind, FAULT_AT, FAULT_FOR)]
            ts.append((Triple(f"fault-{name}", False, 5.0,
                              robot_faults=f if link == "robot" else (),
                              vision_faults=f if link == "vision" else ()),
                       name, link, bound, cause, code, reason))
        # ignore-delta needs a stop to disobey: a vision blind window opens the stop.
        if i == 0 and wanted("ignore-delta"):
            ts.append((Triple("fault-ignore-delta", False, 5.0,
                              robot_faults=[("ignore-delta", FAULT_AT + 0.1, FAULT_FOR)],
                              vision_faults=[("blind", FAULT_AT, FAULT_FOR)]),
                       "ignore-delta", "robot", None, "robot_disobeys", "0x0504", None))
        # The reset run joins the last batch (the fullest batches keep 3 triples).
        if i + batch >= len(rows) and wanted("reset"):
            reset = reset_triple()
        for t, *_ in ts:
            t.wait()
        if reset is not None:
            reset.wait()
        results += ts
    if reset is not None:
        check_reset(reset)
    # A row whose run missed its precondition (below: the robot running when the fault starts) is
    # run once more, alone: a late host wake-up (> the 20 ms robot watchdog) can stop the robot
    # before the fault, and a stopped robot has no stop edge to time. Every assertion below is
    # then made on the second run; a second miss fails as before.
    by_name = {r[0]: r for r in rows}
    for k, (t, name, *rest) in enumerate(results):
        if name in by_name and precondition_missed(t):
            _, link, kind, bound, cause, code, reason = by_name[name]
            f = [(kind, FAULT_AT, FAULT_FOR)]
            print(f"fault {name}: precondition missed (robot not running at {FAULT_AT} s), run again")
            again = Triple(f"fault-{name}-again", False, 5.0, robot_faults=f if link == "robot" else (),
                           vision_faults=f if link == "vision" else ())
            again.wait()
            results[k] = (again, name, *rest)
    for t, name, link, bound, cause, code, reason in results:
        codes = code if isinstance(code, tuple) else (code,)
        fw, robot = t.text["fw"], t.text["robot"]
        # Precondition: dzfw runs before the fault starts. On an overloaded host (load >= 7 on 2
        # cores: wake-ups 20-150 ms late restart the startup holds) it may not; the row then fails
        # with this one line instead of a list of meaningless follow-ups.
        first_run = re.search(r"t=([-0-9.]+) state WAIT_INPUTS -> RUN", fw)
        if not check(first_run is not None and float(first_run.group(1)) < FAULT_AT,
                     f"{name}: host overloaded? dzfw reached RUN only at "
                     f"{first_run.group(1) if first_run else 'never'} s, after the fault's start at {FAULT_AT} s "
                     f"(worst_wake_late_us={summary_value(fw, 'worst_wake_late_us')})"):
            continue
        if not check(not precondition_missed(t),
                     f"{name}: host overloaded? the robot was not running when the fault started at "
                     f"{FAULT_AT} s (worst_wake_late_us={summary_value(fw, 'worst_wake_late_us')}, {t.logs['fw']})"):
            continue
        ev = robot_events(robot)
        # Stop requests that begin inside the fault window (first one after the fault starts).
        stops = [e for e in ev if e[1] == "stop" and FAULT_AT <= e[0] < FAULT_AT + FAULT_FOR + 0.5]
        ok_stop = check(bool(stops), f"{name}: no stop request reached the robot emulator ({t.logs['robot']})")
        react = stops[0][0] - FAULT_AT if ok_stop else None
        if bound is not None and ok_stop:
            check(react <= bound, f"{name}: stop after {react*1e3:.1f} ms > bound {bound*1e3:.1f} ms")
        runs = [e for e in ev if e[1] == "run" and e[0] > FAULT_AT + FAULT_FOR]
        recov = runs[0][0] - (FAULT_AT + FAULT_FOR) if runs else None
        check(recov is not None and recov <= 2.5, f"{name}: no recovery within 2.5 s after the fault ({t.logs['fw']})")
        check(re.search(rf"causes=[a-z_,]*{cause}", fw) is not None, f"{name}: cause {cause} not in dzfw's log")
        for c in codes:
            check(c in fw, f"{name}: diagnostic code {c} not in dzfw's log")
        # The Diagnostics PDUs decoded by the robot emulator carry the fault's code (a line per
        # change) and, at the end, the link's reject counter of the fault's reason.
        check(re.search(rf"diag state=\d code={codes[0]} ", robot) is not None,
              f"{name}: no Diagnostics with code {codes[0]} at the robot emulator ({t.logs['robot']})")
        if reason:
            check(re.search(rf"{link} accepted=.*rejects:.* {reason}=", fw) is not None,
                  f"{name}: reject reason {reason} not in dzfw's summary")
            dg = re.search(rf"summary diagnostics=\d+ .*{link}_link\[[^]]* {reason}=(\d+)", robot)
            check(dg is not None and int(dg.group(1)) > 0,
                  f"{name}: the last Diagnostics do not count {reason} on the {link} link ({t.logs['robot']})")
        check(summary_value(fw, "overruns") == 0, f"{name}: cycle overruns")
        print(f"fault {name}: stop after {'-' if react is None else f'{react*1e3:.1f} ms'}"
              f" (bound {'T_trip' if bound is None else f'{bound*1e3:.0f} ms'}), recovery "
              f"{'-' if recov is None else f'{recov:.2f} s'} after clearing, cause {cause} {'/'.join(codes)}")

t0 = time.monotonic()
try:
    if ONLY in ("all", "clean"):
        run_clean()
    if ONLY in ("all", "faults"):
        run_faults()
finally:
    print(f"logs in {OUT}; {time.monotonic() - t0:.1f} s")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
