#!/usr/bin/env python3
"""Static worst-case stack depth of a target image (docs/target-build.md, "Stack").

Walks the call graph of GCC's -fcallgraph-info=su files (<object>.ci: every compiled function,
its frame from -fstack-usage, its direct calls) from a root function. Functions without a .ci
node (newlib, libgcc: sinf, memcpy, __aeabi_*) are read from the linked image's disassembly:
frame = push/stmdb registers + vpush registers + `sub sp, #imm` of the prologue, calls = bl /
tail-call b.w to a function symbol. FAILS (exit 1) on recursion, on a dynamic or unknown frame,
on an indirect call (__indirect_call, blx rN) and on a bound above --budget.

  stack-bound.py --elf IMAGE.elf --ci-root OBJ_DIR [--ci-root ...] --root REGEX [--root ...]
                 [--budget BYTES] [--irq HANDLER ...] [--init-array-caller FN] [--report FILE]
--irq adds, to every bound, the deepest of the listed interrupt handlers plus the Cortex-M
exception entry frame with FP context (26 words + 4 B alignment = 108 B, ARMv7-M ARM B1.5.7): one
interrupt level (the images run one interrupt, SysTick). --init-array-caller resolves that
function's indirect calls to the image's .init_array entries (the static constructors)."""
import argparse
import glob
import re
import subprocess
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "((?:[^"\\]|\\.)*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')


def load_ci(root):
    frames, calls, names, kinds = {}, {}, {}, {}
    for path in glob.glob(root + "/**/*.ci", recursive=True):
        if "CompilerId" in path:
            continue
        with open(path, errors="replace") as f:
            text = f.read()
        for title, label in NODE.findall(text):
            m = FRAME.search(label)
            key = title.split(":")[-1] if ":" in title else title
            names.setdefault(key, label.split("\\n")[0])
            if m:
                frames[key] = max(frames.get(key, 0), int(m.group(1)))
                kinds[key] = m.group(2)
        for src, dst in EDGE.findall(text):
            s = src.split(":")[-1]
            d = dst.split(":")[-1]
            calls.setdefault(s, set()).add(d)
    return frames, calls, names, kinds


def load_elf(elf):
    dis = subprocess.run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", elf], check=True,
                         capture_output=True, text=True).stdout
    funcs, cur = {}, None
    for line in dis.splitlines():
        m = re.match(r"^[0-9a-f]+ <([^>]+)>:$", line)
        if m:
            cur = m.group(1)
            funcs[cur] = []
        elif cur and "\t" in line:
            funcs[cur].append(line.split("\t", 1)[1].strip())
    return funcs


def init_array(elf):
    """Function names of the image's .init_array entries (static constructors)."""
    sym = {}
    for line in subprocess.run(["arm-none-eabi-nm", elf], check=True, capture_output=True, text=True).stdout.splitlines():
        p = line.split()
        if len(p) == 3 and p[1] in "tTwW":
            sym[int(p[0], 16) & ~1] = p[2]
    dump = subprocess.run(["arm-none-eabi-objdump", "-s", "-j", ".init_array", elf], capture_output=True,
                          text=True).stdout
    out = set()
    for line in dump.splitlines():
        m = re.match(r"^ ([0-9a-f]{4,8}) ((?:[0-9a-f]{8} ?){1,4})", line)
        if m:
            for w in m.group(2).split():
                v = int.from_bytes(bytes.fromhex(w), "little") & ~1
                out.add(sym.get(v, "0x%x" % v))
    return out


def regs(spec):
    n = 0
    for part in spec.split(","):
        part = part.strip()
        m = re.match(r"([rsd])(\d+)-[rsd](\d+)", part)
        if m:
            n += (int(m.group(3)) - int(m.group(2)) + 1) * (8 if m.group(1) == "d" else 4)
        elif part:
            n += 8 if part.startswith("d") else 4
    return n


def elf_node(funcs, name):
    """(frame, callees, indirect) of a library function from its disassembly."""
    frame, callees, indirect = 0, set(), False
    for i, ins in enumerate(funcs[name]):
        op = ins.split()[0] if ins.split() else ""
        m = re.search(r"\{([^}]*)\}", ins)
        if i < 16 and m and (op.startswith("push") or (op.startswith("stmdb") and "sp!" in ins)):
            frame += regs(m.group(1))
        elif i < 16 and m and op.startswith("vpush"):
            frame += regs(m.group(1))
        elif i < 16 and re.match(r"sub(w|\.w)?\s+sp, (sp, )?#\d+", ins.replace(op, op, 1)):
            frame += int(re.search(r"#(\d+)", ins).group(1))
        if op.startswith("bl") and not op.startswith("blx"):
            t = re.search(r"<([^>+]+)>", ins)
            if t:
                callees.add(t.group(1))
        elif op.startswith("blx"):
            indirect = True
        elif op in ("b.w", "b") and re.search(r"<([^>+]+)>$", ins):
            t = re.search(r"<([^>+]+)>$", ins).group(1)
            if t != name and t in funcs:
                callees.add(t)  # tail call
    return frame, callees, indirect


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--elf", required=True)
    ap.add_argument("--ci-root", action="append", required=True)
    ap.add_argument("--root", action="append", required=True)
    ap.add_argument("--budget", type=int, default=0)
    ap.add_argument("--irq", action="append", default=[])
    ap.add_argument("--init-array-caller")
    ap.add_argument("--report")
    a = ap.parse_args()
    frames, calls, names, kinds = {}, {}, {}, {}
    for root in a.ci_root:
        fr, ca, na, ki = load_ci(root)
        for k, v in fr.items():
            frames[k] = max(frames.get(k, 0), v)
        for k, v in ca.items():
            calls.setdefault(k, set()).update(v)
        names.update(na)
        kinds.update(ki)
    funcs = load_elf(a.elf)
    if a.init_array_caller:
        init = init_array(a.elf)
        c = calls.setdefault(a.init_array_caller, set())
        c.discard("__indirect_call")
        c.update(init)
    errors, memo, lines = [], {}, []

    def node(f):
        if f in frames:
            if kinds.get(f) != "static":
                errors.append("dynamic frame (%s): %s" % (kinds.get(f), names.get(f, f)))
            if "__indirect_call" in calls.get(f, ()):
                errors.append("unresolved indirect call in %s" % names.get(f, f))
            return frames[f], {c for c in calls.get(f, ()) if c != "__indirect_call"}
        if f in funcs:
            fr, cs, ind = elf_node(funcs, f)
            if ind:
                errors.append("indirect call (blx) in library function %s" % f)
            return fr, cs
        errors.append("unknown frame: %s (neither a .ci node nor in the image)" % f)
        return 0, set()

    def depth(f, stack):
        if f in stack:
            errors.append("recursion: " + " -> ".join(stack[stack.index(f):] + [f]))
            return 0, []
        if f in memo:
            return memo[f]
        fr, cs = node(f)
        best, path = 0, []
        for c in sorted(cs):
            d, p = depth(c, stack + [f])
            if d > best:
                best, path = d, p
        memo[f] = (fr + best, [(f, fr)] + path)
        return memo[f]

    status = 0
    a.extra = 0
    for h in a.irq:
        d, path = depth(h, [])
        a.extra = max(a.extra, 108 + d)
        lines.append("interrupt allowance: %d B (108 B FP exception frame + %d B %s)" % (108 + d, d, h))
    for pattern in a.root:
        rx = re.compile(pattern)
        roots = sorted(f for f in set(frames) | set(funcs) if rx.search(f) and f in funcs)
        if not roots:
            errors.append("root %s: no such function in the image" % pattern)
            continue
        for r in roots:
            d, path = depth(r, [])
            total = d + a.extra
            lines.append("stack bound %d B (%d B call tree + %d B allowance) from %s"
                         % (total, d, a.extra, names.get(r, r)))
            lines.append("  deepest path:")
            for f, fr in path:
                lines.append("    %7d  %s" % (fr, names.get(f, f)[:150]))
            if a.budget and total > a.budget:
                errors.append("bound %d B from %s exceeds the budget %d B" % (total, r, a.budget))
    for e in sorted(set(errors)):
        lines.append("ERROR: " + e)
        status = 1
    out = "\n".join(lines) + "\n"
    sys.stdout.write(out)
    if a.report:
        with open(a.report, "w") as f:
            f.write(out)
    return status


if __name__ == "__main__":
    sys.exit(main())
