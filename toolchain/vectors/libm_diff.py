#!/usr/bin/env python3
"""Target newlib vs host glibc float libm (docs/numerics.md): reads the dump of
hal/target/trig_probe.cpp (sinf, cosf over [-64, 64] rad and asinf over [-1, 1], 2^18 samples,
same float arguments as computed there) and compares each with the host's sinf/cosf/asinf
(ctypes, glibc) bit for bit: count of differing results and the largest difference in ulps.

  libm_diff.py DUMP.bin"""
import ctypes
import ctypes.util
import math
import struct
import sys

libm = ctypes.CDLL(ctypes.util.find_library("m"))
for f in ("sinf", "cosf", "asinf"):
    getattr(libm, f).restype = ctypes.c_float
    getattr(libm, f).argtypes = [ctypes.c_float]


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def ordered(u):
    return u if u < 0x80000000 else 0x80000000 - u


def main():
    data = open(sys.argv[1], "rb").read()
    n = len(data) // 12
    words = struct.unpack("<%dI" % (3 * n), data[: 12 * n])
    diff = {"sinf": [0, 0], "cosf": [0, 0], "asinf": [0, 0]}
    for k in range(n):
        t = f32(k / n)  # k / 2^18 is exact in float
        x = f32(-64.0 + f32(128.0 * t))
        y = f32(-1.0 + f32(2.0 * t))
        for j, (name, arg) in enumerate((("sinf", x), ("cosf", x), ("asinf", y))):
            host = struct.unpack("<I", struct.pack("<f", getattr(libm, name)(arg)))[0]
            tgt = words[3 * k + j]
            if host != tgt:
                d = abs(ordered(host) - ordered(tgt))
                diff[name][0] += 1
                diff[name][1] = max(diff[name][1], d)
    for name, (cnt, ulps) in diff.items():
        print("%-6s %d samples: %d differ (newlib vs glibc), max %d ulp" % (name, n, cnt, ulps))


if __name__ == "__main__":
    main()
