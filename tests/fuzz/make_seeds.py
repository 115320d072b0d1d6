#!/usr/bin/env python3
"""Writes the committed seed corpus of every fuzz target (tests/fuzz/corpus/<target>/) from the
spec's test vectors (tests/protocol/vectors_hex.inc). Run from anywhere:
    python3 tests/fuzz/make_seeds.py
"""
import os
import re
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
INC = os.path.join(HERE, "..", "protocol", "vectors_hex.inc")


def crc32c(data):
    reg = 0xFFFFFFFF
    for b in data:
        reg ^= b
        for _ in range(8):
            reg = (reg >> 1) ^ 0x82F63B78 if reg & 1 else reg >> 1
    return reg ^ 0xFFFFFFFF


def seal(body):
    c = crc32c(body) or 1
    return body + struct.pack("<I", c)


def cobs(data):
    out, block = bytearray(), bytearray()
    for i, b in enumerate(data):
        if b == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
            continue
        block.append(b)
        if len(block) == 254:
            out += b"\xff" + block
            block = bytearray()
            if i + 1 == len(data):
                return bytes(out)
    return bytes(out + bytes([len(block) + 1]) + block)


def fragments(pdu, base_off):
    n = (len(pdu) + 61) // 62
    frames = []
    for k in range(n):
        chunk = pdu[62 * k:62 * k + 62].ljust(62, b"\0")
        frames.append(bytes([base_off + k, 0]) + bytes([(k << 4) | (n - 1), pdu[4]]) + chunk)
    return frames


def main():
    vec = {}
    for name, hx in re.findall(r'\{"([^"]+)", "([0-9a-f]+)"\}', open(INC).read()):
        vec[name.split(":")[0]] = bytes.fromhex(hx)
    seeds = {t: [] for t in ("robot_state", "speed_command", "human_frame", "diagnostics", "reset_request", "cobs",
                             "can_reassembly", "receiver")}
    for k, v in vec.items():
        seeds[{"RS": "robot_state", "SC": "speed_command", "HF": "human_frame",
               "DG": "diagnostics", "RR": "reset_request"}[k[:2]]].append(v)
    seeds["cobs"] = [cobs(vec["SC-1"]), cobs(vec["RS-2"]), cobs(vec["HF-2"]), cobs(b""),
                     cobs(bytes(range(1, 256)) * 2)]
    offs = {1: 0x10, 2: 0x00, 4: 0x20}
    can = [b"".join(fragments(vec[k], offs[vec[k][0]])) for k in ("RS-1", "SC-2", "DG-2")]
    can.append(b"".join(reversed(fragments(vec["RS-2"], 0x10))))
    seeds["can_reassembly"] = can
    # Receiver: 6 consecutive RobotStates every 2 ms (RS-1 re-sequenced), one repeated, one lost.
    rs = bytearray(vec["RS-1"][:-4])
    stream = b""
    for i, seq in enumerate([1, 2, 3, 3, 5, 6, 7]):
        struct.pack_into("<II", rs, 4, seq, 2000 * seq)
        pdu = seal(bytes(rs))
        stream += struct.pack("<HB", 2000, len(pdu)) + pdu
    seeds["receiver"] = [stream, stream[:3 + 84] + struct.pack("<HB", 9000, 0)]
    for t, items in seeds.items():
        d = os.path.join(HERE, "corpus", t)
        os.makedirs(d, exist_ok=True)
        for f in os.listdir(d):
            os.remove(os.path.join(d, f))
        for i, s in enumerate(items):
            with open(os.path.join(d, "seed-%02d" % i), "wb") as fh:
                fh.write(s)
        print("%s: %d seeds" % (t, len(items)))


if __name__ == "__main__":
    main()
