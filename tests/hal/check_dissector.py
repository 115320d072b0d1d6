#!/usr/bin/env python3
"""ctest hal_wireshark_dissector: writes the test capture (hal_wireshark_pcap, PDUs from the
protocol's encoders), decodes it with tshark and sim/wireshark/dangerzone.lua, and asserts the
decoded field values of every frame and that expert info flags each corrupted frame (severity
error or warning) and no good one; the hex vectors of docs/protocol.md appendix A decode with
their type, a good CRC and no error. Exit 0 on success, 1 with the differences otherwise.
As root, Debian's tshark 4.0 loads -X lua_script without any -o option or environment change
(it prints a "Running as user root" warning only). Bounded: tshark gets 30 s."""
import argparse
import subprocess
import sys

SEVERITY_NOTE, SEVERITY_WARN, SEVERITY_ERROR = 0x00400000, 0x00600000, 0x00800000

FIELDS = [
    "frame.number", "dangerzone.type", "dangerzone.sequence", "dangerzone.crc.status",
    "dangerzone.reject", "dangerzone.seq.status", "_ws.expert.severity", "_ws.expert.message",
    "dangerzone.rs.joint_count", "dangerzone.rs.applied_delta", "dangerzone.rs.q_urad",
    "dangerzone.rs.qd_n_rad_s", "dangerzone.sc.delta", "dangerzone.sc.delta_value",
    "dangerzone.sc.stop_request", "dangerzone.sc.stop_category", "dangerzone.sc.diagnostic_code",
    "dangerzone.sc.echo_robot_sequence", "dangerzone.hf.latency_us",
    "dangerzone.hf.sensor_status", "dangerzone.hf.shape.kind", "dangerzone.hf.shape.radius_um",
    "dangerzone.hf.point.x_um", "dangerzone.dg.cycles", "dangerzone.dg.link.lost",
    "dangerzone.can.fragment_index", "dangerzone.connection_id", "dangerzone.rr.nonce",
    "dangerzone.rr.requester_id", "dangerzone.dg.reset_nonce",
]

GOOD_RS = {"dangerzone.rs.joint_count": "6", "dangerzone.rs.applied_delta": "32768",
           "dangerzone.rs.q_urad": "0|1570796|-1570796|3141593|-64000000|64000000|0"}
# frame number -> expected values (fields not listed are not checked) and whether corrupted.
EXPECT = {
    1: ({"dangerzone.type": "1", "dangerzone.sequence": "1", "dangerzone.crc.status": "good",
         "dangerzone.reject": "accepted", "dangerzone.seq.status": "first",
         "dangerzone.rs.qd_n_rad_s": "0.1|-0.2|0|100|-100|1e-06|0", **GOOD_RS}, False),
    2: ({"dangerzone.type": "2", "dangerzone.sc.delta": "40000",
         "dangerzone.sc.delta_value": "0.610360875867857", "dangerzone.sc.stop_request": "0",
         "dangerzone.sc.echo_robot_sequence": "1", "dangerzone.reject": "accepted"}, False),
    3: ({"dangerzone.type": "3", "dangerzone.sequence": "7", "dangerzone.hf.latency_us": "33000",
         "dangerzone.hf.sensor_status": "1", "dangerzone.hf.shape.kind": "1|2|3",
         "dangerzone.hf.shape.radius_um": "120000|60000|0",
         "dangerzone.hf.point.x_um": "1500000|1400000|1450000|0|100000|0|0",
         "dangerzone.reject": "accepted"}, False),
    4: ({"dangerzone.sequence": "2", "dangerzone.seq.status": "ok",
         "dangerzone.reject": "accepted"}, False),
    5: ({"dangerzone.crc.status": "bad", "dangerzone.reject": "crc_mismatch"}, True),
    6: ({"dangerzone.sequence": "2", "dangerzone.seq.status": "repeated",
         "dangerzone.reject": "repeated"}, True),
    7: ({"dangerzone.sequence": "5", "dangerzone.seq.status": "gap",
         "dangerzone.reject": "accepted"}, True),
    8: ({"dangerzone.reject": "all_zero"}, True),
    9: ({"dangerzone.reject": "crc_mismatch"}, True),
    10: ({"dangerzone.sc.delta": "0", "dangerzone.sc.stop_request": "1",
          "dangerzone.sc.stop_category": "1", "dangerzone.sc.diagnostic_code": "0x0101",
          "dangerzone.reject": "accepted", "_ws.expert.severity": str(SEVERITY_NOTE)}, False),
    11: ({"dangerzone.type": "4", "dangerzone.dg.cycles": "500", "dangerzone.dg.link.lost": "2|0",
          "dangerzone.reject": "accepted"}, False),
    12: ({"dangerzone.type": "1|2", "dangerzone.sequence": "9|3",
          "dangerzone.reject": "accepted|accepted", "dangerzone.can.fragment_index": "1|0|0",
          "dangerzone.sc.delta": "65535", **GOOD_RS}, False),
    13: ({"dangerzone.can.fragment_index": "0", "dangerzone.type": ""}, False),
    14: ({"dangerzone.type": "1", "dangerzone.sequence": "10", "dangerzone.seq.status": "ok",
          "dangerzone.reject": "accepted", "dangerzone.can.fragment_index": "1"}, False),
    15: ({"dangerzone.type": "2", "dangerzone.reject": "crc_mismatch"}, True),
    16: ({"dangerzone.reject": "bad_version"}, True),
    17: ({"dangerzone.reject": "field_range"}, True),
}
EXPECT_MESSAGES = {5: "computed", 6: "Sequence 2 repeated",
                   7: "Sequence gap: 2 PDU(s) lost before 5", 8: "Every byte of the PDU is 0x00",
                   16: "Protocol version 2", 17: "stop_category 3"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pcap-tool", required=True)
    ap.add_argument("--lua", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--tshark", default="tshark")
    a = ap.parse_args()
    gen = subprocess.run([a.pcap_tool, a.out], check=True, timeout=30, capture_output=True,
                         text=True)
    # The spec's vectors (docs/protocol.md appendix A), appended by the tool: "vector N TYPE NAME".
    vectors = {}
    for line in gen.stdout.splitlines():
        _, n, t, name = line.split(" ", 3)
        vectors[int(n)] = (t, name)
    cmd = [a.tshark, "-n", "-X", "lua_script:" + a.lua, "-r", a.out, "-T", "fields",
           "-E", "separator=/t", "-E", "aggregator=|", "-E", "occurrence=a"]
    for f in FIELDS:
        cmd += ["-e", f]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    if res.returncode != 0:
        print("tshark failed:", res.returncode, res.stderr, file=sys.stderr)
        return 1
    if "Lua" in res.stderr and "rror" in res.stderr:
        print("Lua error:", res.stderr, file=sys.stderr)
        return 1
    rows = {}
    for line in res.stdout.splitlines():
        cols = line.split("\t")
        cols += [""] * (len(FIELDS) - len(cols))
        rows[int(cols[0])] = dict(zip(FIELDS, cols))
    errors = []
    if len(vectors) < 12:
        errors.append(f"only {len(vectors)} spec vectors in the capture")
    if sorted(rows) != sorted(list(EXPECT) + list(vectors)):
        errors.append(f"frames {sorted(rows)}, expected {sorted(EXPECT)} + vectors")
    # Every spec vector: its type, a good CRC, no error-severity expert info (a sequence
    # warning between vectors of one connection is allowed: they are not one stream).
    for n, (t, name) in vectors.items():
        got = rows.get(n, {})
        sev = [int(s) for s in got.get("_ws.expert.severity", "").split("|") if s]
        if got.get("dangerzone.type") != t or got.get("dangerzone.crc.status") != "good" or \
                any(s >= SEVERITY_ERROR for s in sev):
            errors.append(f"spec vector {name!r} (frame {n}): type {got.get('dangerzone.type')}, "
                          f"CRC {got.get('dangerzone.crc.status')}, severities {sev}")
    rr1 = [n for n, (_, name) in vectors.items() if name.startswith("RR-1")]
    if not rr1 or rows.get(rr1[0], {}).get("dangerzone.rr.nonce") != "0x6b8b4567" or \
            rows.get(rr1[0], {}).get("dangerzone.rr.requester_id") != "1":
        errors.append(f"spec vector RR-1: {rows.get(rr1[0] if rr1 else -1)}")
    dg3 = [n for n, (_, name) in vectors.items() if name.startswith("DG-3")]
    if not dg3 or rows.get(dg3[0], {}).get("dangerzone.dg.reset_nonce") != "0xffffffff":
        errors.append("spec vector DG-3: reset_nonce is not 0xffffffff")
    sc1 = [n for n, (_, name) in vectors.items() if name.startswith("SC-1")]
    if not sc1 or rows.get(sc1[0], {}).get("dangerzone.sc.delta") != "32767":
        errors.append("spec vector SC-1: delta is not floor(0.5 * 65535) = 32767")
    for n, (want, corrupted) in EXPECT.items():
        got = rows.get(n, {})
        for k, v in want.items():
            if got.get(k) != v:
                errors.append(f"frame {n}: {k} = {got.get(k)!r}, expected {v!r}")
        sev = [int(s) for s in got.get("_ws.expert.severity", "").split("|") if s]
        flagged = any(s >= SEVERITY_WARN for s in sev)
        if flagged != corrupted:
            errors.append(f"frame {n}: expert severities {sev}; corrupted = {corrupted}")
        msg = EXPECT_MESSAGES.get(n)
        if msg and msg not in got.get("_ws.expert.message", ""):
            errors.append(f"frame {n}: expert message {got.get('_ws.expert.message')!r} "
                          f"lacks {msg!r}")
    for e in errors:
        print("FAIL", e)
    print(f"hal_wireshark_dissector: {len(EXPECT)} frames + {len(vectors)} spec vectors, "
          f"{len(errors)} differences")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
