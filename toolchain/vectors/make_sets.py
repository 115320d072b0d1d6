#!/usr/bin/env python3
"""Certification-vector scenario sets (docs/vectors.md): writes `dz check` scenarios, one JSON
per line, into OUT/<set>.jsonl for `dz vectors export`. Deterministic (fixed seeds).

  make_sets.py --dz build/host-release/sim/dz --out DIR [--size small|full]

Sets: paper (the paper's three experiments, Section V.B, cycle by cycle in scaled time, closed
loop through `dz check --batch` in float), property (random safety-property scenarios), human
(the benchmark humanoid: 15 capsules and 360 triangles), edge (domain edge and bad inputs that
JSON can carry; NaN/Inf come from `dz vectors export --derive-bad`), dh (random DH chains of
3-7 joints)."""
import argparse
import json
import math
import os
import random
import subprocess

SMALL = {"paper_dt": 0.1, "property": 24, "human_states": 2, "dh": 15}
FULL = {"paper_dt": 0.002, "property": 400, "human_states": 20, "dh": 300}

Q0 = [-1.0, 0.3, -0.4, 0, 0.6, 0]
Q1 = [1.0, 0.3, -0.4, 0, 0.6, 0]


def trapezoid(tau, duration=5.0, accel=1.0):
    v = 1.0 / (duration - accel)
    if tau <= 0:
        return 0.0, 0.0
    if tau >= duration:
        return 1.0, 0.0
    if tau < accel:
        return 0.5 * v * tau * tau / accel, v * tau / accel
    if tau < duration - accel:
        return 0.5 * v * accel + v * (tau - accel), v
    u = duration - tau
    return 1 - 0.5 * v * u * u / accel, v * u / accel


def paper_scenario(q, qd, x, ident):
    return {"id": ident, "robot": "comau_smartsix", "q": q, "qd_nominal": qd,
            "braking": {"mode": "constant", "Tb": 0.2823, "Tr": 0.0},
            "parameters": "paper_reproduction",
            "margin": {"policy": "paper_reproduction", "age": 1.0 / 30.0},
            "obstacles": [{"type": "capsule", "a": [x, 0, 0], "b": [x, 0, 1.8], "r": 0.2}],
            "method": "analytic", "tolerance": 1e-3, "scalar": "float"}


def paper_set(dz, dt):
    """Experiments 1-3: human far (2.2 m), near (1.3 m), too close then walking away."""
    human = [lambda t: 2.2, lambda t: 1.3,
             lambda t: 1.0 if t < 8.0 else min(3.0, 1.0 + 1.6 * (t - 8.0))]
    t_end = [20.0, 30.0, 30.0]
    proc = subprocess.Popen([dz, "check", "--batch"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            text=True, bufsize=1)
    out = []
    for e in range(3):
        tau, k = 0.0, 0
        while k * dt <= t_end[e] and tau < 5.0:
            t = k * dt
            sigma, rate = trapezoid(tau)
            q = [a + sigma * (b - a) for a, b in zip(Q0, Q1)]
            qd = [rate * (b - a) for a, b in zip(Q0, Q1)]
            s = paper_scenario(q, qd, human[e](t), "exp%d-cycle%d" % (e + 1, k))
            proc.stdin.write(json.dumps(s) + "\n")
            r = json.loads(proc.stdout.readline())
            if r.get("status") != "ok":
                raise SystemExit("paper set: %s: %s" % (s["id"], r))
            out.append(s)
            tau += r["delta"] * dt  # scaled time (Section V.A)
            k += 1
    proc.stdin.close()
    proc.wait()
    return out


def strict_braking(rng, n):
    if rng.random() < 0.5:
        return {"mode": "constant", "Tb": rng.uniform(0.05, 0.5), "Tr": rng.uniform(0.002, 0.05)}
    return {"mode": "adaptive", "qdd_max": [rng.uniform(2, 20) for _ in range(n)],
            "Tr": rng.uniform(0.002, 0.05)}


def rand_point(rng, lo=-1.5, hi=1.5, zlo=0.0, zhi=2.0):
    return [rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(zlo, zhi)]


def rand_obstacle(rng):
    kind = rng.randrange(5)
    c = rand_point(rng)
    if kind == 0:
        return {"type": "point", "p": c}
    if kind == 1:
        return {"type": "sphere", "c": c, "r": rng.uniform(0, 0.3)}
    if kind == 2:
        return {"type": "capsule", "a": c, "b": [x + rng.uniform(-0.4, 0.4) for x in c], "r": rng.uniform(0, 0.2)}
    if kind == 3:
        return {"type": "convex", "vertices": [[x + rng.uniform(-0.2, 0.2) for x in c] for _ in range(3)]}
    h = [rng.uniform(0.02, 0.3) for _ in range(3)]
    verts = [[c[0] + sx * h[0], c[1] + sy * h[1], c[2] + sz * h[2]]
             for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    verts += [c, [c[0] + 0.3 * h[0], c[1], c[2]]]  # interior points: not every vertex extreme
    return {"type": "convex", "vertices": verts}


def property_set(n):
    rng = random.Random(11)
    out = []
    for i in range(n):
        q = [rng.uniform(-1.0, 1.0) for _ in range(6)]
        qd = [rng.uniform(-1.0, 1.0) for _ in range(6)]
        s = {"id": "property-%d" % i, "robot": rng.choice(["comau_smartsix", "ur5e"]), "q": q,
             "qd_nominal": qd, "braking": strict_braking(rng, 6),
             "obstacles": [rand_obstacle(rng) for _ in range(rng.randint(1, 20))],
             "method": rng.choice(["analytic", "analytic", "exact", "sampled"]),
             "clearance": rng.choice([0.0, rng.uniform(0, 0.15)]), "scalar": "float"}
        if rng.random() < 0.3:
            s["margin"] = {"policy": "iso_ts_15066", "age": rng.uniform(0, 0.05)}
        out.append(s)
    return out


def humanoid(x):
    """The benchmark's humanoid (tests/bench/bench_delta.cpp): 15 capsules at (x, 0.25, 0)."""
    P = lambda a, b, c: [x + a, 0.25 + b, c]
    return [
        (P(0, -0.12, 0.05), P(0, -0.12, 0.45), 0.07), (P(0, -0.12, 0.45), P(0, -0.11, 0.88), 0.08),
        (P(0, 0.12, 0.05), P(0, 0.12, 0.45), 0.07), (P(0, 0, 0.95), P(0, 0, 1.15), 0.14),
        (P(0, 0, 1.15), P(0, 0, 1.40), 0.16), (P(0, -0.22, 1.42), P(-0.10, -0.28, 1.15), 0.05),
        (P(-0.10, -0.28, 1.15), P(-0.35, -0.25, 1.05), 0.045), (P(-0.35, -0.25, 1.05), P(-0.45, -0.24, 1.02), 0.05),
        (P(0, 0.22, 1.42), P(0, 0.28, 1.15), 0.05), (P(0, 0.28, 1.15), P(0, 0.30, 0.90), 0.045),
        (P(0, 0.30, 0.90), P(0, 0.31, 0.80), 0.05), (P(0, 0, 1.45), P(0, 0, 1.55), 0.06),
        (P(0, 0, 1.62), P(0, 0, 1.72), 0.11), (P(0, 0.12, 0.45), P(0, 0.11, 0.88), 0.08),
        (P(0, -0.2, 1.40), P(0, 0.2, 1.40), 0.06)]


def tessellate(a, b, r, sectors=6):
    """Capsule -> 24 triangles of a closed mesh containing it (circumscribed rings + poles)."""
    ax = [b[i] - a[i] for i in range(3)]
    L = math.sqrt(sum(v * v for v in ax)) or 1.0
    u = [v / L for v in ax]
    t = [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0]
    s = [u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]]
    n = math.sqrt(sum(v * v for v in s))
    s = [v / n for v in s]
    w = [u[1] * s[2] - u[2] * s[1], u[2] * s[0] - u[0] * s[2], u[0] * s[1] - u[1] * s[0]]
    rr = r / math.cos(math.pi / sectors) / math.cos(math.pi / 4)
    ring = lambda c: [[c[i] + rr * (math.cos(2 * math.pi * k / sectors) * s[i] + math.sin(2 * math.pi * k / sectors) * w[i])
                       for i in range(3)] for k in range(sectors)]
    ra, rb = ring(a), ring(b)
    pa = [a[i] - rr * u[i] for i in range(3)]
    pb = [b[i] + rr * u[i] for i in range(3)]
    tris = []
    for k in range(sectors):
        m = (k + 1) % sectors
        tris += [[pa, ra[k], ra[m]], [ra[k], rb[k], rb[m]], [ra[k], rb[m], ra[m]], [pb, rb[m], rb[k]]]
    return tris


def human_set(n_states):
    rng = random.Random(13)
    out = []
    for i in range(n_states):
        x = 0.9 + 0.6 * i / max(1, n_states - 1)
        q = [rng.uniform(-0.6, 0.6), 0.3, -0.4, 0, rng.uniform(0, 0.8), 0]
        qd = [rng.uniform(0.5, 1.5), 0.2, -0.2, 0, 0.3, 0]
        bones = humanoid(x)
        base = {"robot": "comau_smartsix", "q": q, "qd_nominal": qd,
                "braking": {"mode": "constant", "Tb": 0.2823, "Tr": 0.002}, "method": "analytic",
                "scalar": "float"}
        caps = dict(base, id="human-capsules-%d" % i,
                    obstacles=[{"type": "capsule", "a": a, "b": b, "r": r} for a, b, r in bones])
        tris = dict(base, id="human-triangles-%d" % i,
                    obstacles=[{"type": "convex", "vertices": t} for a, b, r in bones for t in tessellate(a, b, r)])
        out += [caps, tris]
    return out


def edge_set():
    base = {"robot": "comau_smartsix", "q": [0.2, 0.3, -0.4, 0, 0.6, 0], "qd_nominal": [1, 0.5, 0.5, 0, 0.5, 0],
            "braking": {"mode": "constant", "Tb": 0.2823, "Tr": 0.002}, "method": "analytic", "scalar": "float"}
    out = [dict(base, id="edge-valid", obstacles=[{"type": "sphere", "c": [1.2, 0, 1.0], "r": 0.1}])]
    # out of range (the core's domain, docs/safety-domain.md): coordinate > 8 m, radius > 2 m
    out.append(dict(base, id="edge-coordinate-out-of-range", obstacles=[{"type": "point", "p": [9.0, 0, 0]}]))
    out.append(dict(base, id="edge-radius-out-of-range", obstacles=[{"type": "sphere", "c": [1, 0, 1], "r": 2.5}]))
    out.append(dict(base, id="edge-coordinate-at-limit", obstacles=[{"type": "point", "p": [8.0, 0, 0]}]))
    # over capacity: 17 x 128 polytope vertices > the pool's 2048 (kMaxObstacleVertices); 513 shapes
    # (kMaxShapes = 512) is refused by the scenario parser already and cannot be a vector
    out.append(dict(base, id="edge-at-capacity-shapes",
                    obstacles=[{"type": "point", "p": [3.0, 0.01 * i, 0]} for i in range(512)]))
    box = lambda c: [[c[0] + sx * 0.05, c[1] + sy * 0.05, c[2] + sz * 0.05] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    out.append(dict(base, id="edge-over-capacity-vertices",
                    obstacles=[{"type": "convex", "vertices": box([3.0, 0.1 * i, 1.0]) * 16} for i in range(17)]))
    # touching / inside: an obstacle on the robot (delta = 0), one just beyond the zone
    out.append(dict(base, id="edge-touching-link", obstacles=[{"type": "sphere", "c": [0.0, 0, 0.45], "r": 0.05}]))
    out.append(dict(base, id="edge-contact-inside-thick-link", clearance=0.2,
                    obstacles=[{"type": "point", "p": [0.05, 0.0, 0.5]}]))
    out.append(dict(base, id="edge-zero-velocity", qd_nominal=[0] * 6, obstacles=[{"type": "sphere", "c": [1.0, 0, 1.0], "r": 0.1}]))
    out.append(dict(base, id="edge-no-obstacles", obstacles=[]))
    out.append(dict(base, id="edge-strict-rule-Tr", braking={"mode": "constant", "Tb": 0.2823, "Tr": 0.0},
                    obstacles=[{"type": "point", "p": [1.0, 0, 1.0]}]))
    out.append(dict(base, id="edge-tolerance-fine", tolerance=1e-9, obstacles=[{"type": "sphere", "c": [1.0, 0, 1.0], "r": 0.1}]))
    out.append(dict(base, id="edge-qd-at-limit", qd_nominal=[2.4, 0, 0, 0, 0, 0], obstacles=[{"type": "point", "p": [1.0, 0, 1.0]}]))
    return out


def dh_set(n):
    rng = random.Random(17)
    out = []
    for i in range(n):
        nj = 3 + i % 5  # 3..7 joints
        dh = [[rng.uniform(0, 0.4), rng.uniform(0, 0.5), rng.choice([0, math.pi / 2, -math.pi / 2, rng.uniform(-3, 3)]),
               rng.uniform(-1, 1)] for _ in range(nj)]
        robot = {"convention": rng.choice(["standard", "modified"]), "dh": dh,
                 "q_min": [-3] * nj, "q_max": [3] * nj, "qd_max": [3] * nj, "qdd_max": [10] * nj}
        if rng.random() < 0.5:
            robot["flange"] = [rng.uniform(0, 0.2), 0, 0, 0]
        s = {"id": "dh-%d" % i, "robot": robot, "q": [rng.uniform(-3, 3) for _ in range(nj)],
             "qd_nominal": [rng.uniform(-3, 3) for _ in range(nj)], "braking": strict_braking(rng, nj),
             "obstacles": [rand_obstacle(rng) for _ in range(rng.randint(1, 12))],
             "method": rng.choice(["analytic", "exact", "sampled"]), "scalar": "float"}
        out.append(s)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dz", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--size", choices=["small", "full"], default="small")
    a = ap.parse_args()
    p = SMALL if a.size == "small" else FULL
    os.makedirs(a.out, exist_ok=True)
    sets = {"paper": paper_set(a.dz, p["paper_dt"]), "property": property_set(p["property"]),
            "human": human_set(p["human_states"]), "edge": edge_set(), "dh": dh_set(p["dh"])}
    for name, scen in sets.items():
        with open(os.path.join(a.out, name + ".jsonl"), "w") as f:
            for s in scen:
                f.write(json.dumps(s) + "\n")
        print("make_sets: %s: %d scenarios" % (name, len(scen)))


if __name__ == "__main__":
    main()
