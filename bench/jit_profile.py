#!/usr/bin/env python3
"""jit_profile.py — where a lavapipe kernel's time goes, instruction by instruction.

lavapipe writes no perf map for its JIT code, so `perf report` shows the
kernel as anonymous addresses. GALLIVM_DEBUG=asm prints each compiled
function's disassembly with offsets from its start; this script finds where
the largest one (the compute kernel, `cs_co_variant`) was loaded by matching
the sampled instruction pointers against its instruction offsets (the base at
which every sampled address falls on an instruction start), then attributes
the samples:

  GALLIVM_DEBUG=asm perf record -F 1999 -o perf.data \\
      vkray render scenes/cornell-box.json --spp 64 -o /tmp/x.png > asm.txt 2>&1
  perf script -i perf.data -F ip > ips.txt
  bench/jit_profile.py asm.txt ips.txt

(run with an empty MESA_SHADER_CACHE_DIR and VKRAY_KERNEL_CACHE_DIR=off, or
MESA_SHADER_CACHE_DISABLE=1, so that the kernel is compiled, and printed, in
that very process). It prints the share of the samples in the kernel, by
kind of instruction, and the share in lavapipe's lane-by-lane loads: a
masked gather that LLVM turned into eight `testb $bit, mask` / branch /
scalar load / insert steps (bench/README.md, "The small arrays through texel
buffers"), and the hottest 1 KiB windows of the kernel.
"""
import argparse
import collections
import re
import sys

INSTRUCTION = re.compile(r"^\s*([0-9a-f]+):\s*(\S+)\s*(.*)$")
FUNCTION = re.compile(r"^(\w+):$")


def parse_functions(path):
    """{name: [(offset, mnemonic, operands), ...]} of the dump's functions; a
    name met again gets a #n suffix, a function printed without a name line
    (its offsets start at 0 again) is "(unnamed)#n"."""
    functions, current, seen = {}, None, collections.Counter()
    for line in open(path, errors="replace"):
        m = FUNCTION.match(line.strip())
        if m:
            seen[m.group(1)] += 1
            name = m.group(1) if seen[m.group(1)] == 1 else f"{m.group(1)}#{seen[m.group(1)]}"
            current = functions.setdefault(name, [])
            continue
        m = INSTRUCTION.match(line)
        if m and current is not None:
            offset = int(m.group(1), 16)
            if offset == 0 and current:  # a helper printed without a name of its own
                seen["(unnamed)"] += 1
                current = functions.setdefault(f"(unnamed)#{seen['(unnamed)']}", [])
            current.append((offset, m.group(2), m.group(3)))
    return functions


def find_base(instructions, ips):
    """The load address at which the most of the 200 hottest sampled addresses
    fall on instruction starts: the most common difference between one of
    them and an instruction's offset. Returns (how many fall so, the base)."""
    offsets = [o for o, _, _ in instructions]
    hot = [ip for ip, _ in ips.most_common(200)]
    votes = collections.Counter(ip - o for ip in hot for o in offsets)
    if not votes:
        return 0, None
    base, score = votes.most_common(1)[0]
    return score, base


def kind(mnemonic, operands):
    if "gather" in mnemonic:
        return "hardware gather"
    if mnemonic.startswith("call"):
        return "call"
    if mnemonic.startswith("j"):
        return "branch"
    if mnemonic.startswith("test") or mnemonic.startswith("cmp"):
        return "scalar test/compare"
    if ("(%rsp" in operands or "(%rbp" in operands) and mnemonic.startswith(("vmov", "mov")):
        return "spill/reload (stack)"
    if mnemonic.startswith("v") and any(s in mnemonic for s in ("blend", "cmp", "and", "or", "xor", "test")):
        return "vector compare/select/logic"
    if mnemonic.startswith("v") and any(s in mnemonic for s in ("mul", "add", "sub", "div", "fma", "fnma", "sqrt", "rcp", "min", "max")):
        return "vector arithmetic"
    if mnemonic.startswith(("vmov", "vbroadcast", "vperm", "vinsert", "vextract", "vpunpck", "vshuf",
                            "vunpck", "vpshuf", "vpbroadcast", "vpinsr", "vpextr", "vpmov")):
        return "vector move/shuffle/insert"
    if mnemonic.startswith("v"):
        return "vector other"
    return "scalar other"


def lane_by_lane_loads(instructions):
    """Index ranges of the lane-by-lane load sequences: from `testb $1, ...`
    to the `testb $-128, ...` that ends it, plus their address extraction."""
    ranges, i = [], 0
    while i < len(instructions):
        _, mnemonic, operands = instructions[i]
        if mnemonic == "testb" and operands.startswith("$1,"):
            j = i
            while j < len(instructions) and j < i + 60:
                if instructions[j][1] == "testb" and instructions[j][2].startswith("$-128"):
                    break
                j += 1
            ranges.append((max(0, i - 3), min(len(instructions), j + 5)))
            i = j + 1
        else:
            i += 1
    return ranges


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("asm", help="the GALLIVM_DEBUG=asm output")
    p.add_argument("ips", help="`perf script -F ip` output: one sampled address a line, in hex")
    p.add_argument("--function", help="the function to attribute (default: the largest)")
    args = p.parse_args()

    functions = parse_functions(args.asm)
    if not functions:
        sys.exit(f"{args.asm}: no GALLIVM_DEBUG=asm functions in it")
    name = args.function or max(functions, key=lambda n: len(functions[n]))
    instructions = functions[name]
    ips = collections.Counter()
    for line in open(args.ips):
        field = line.split()[0] if line.split() else ""
        if re.fullmatch(r"[0-9a-f]+", field):
            ips[int(field, 16)] += 1
    total = sum(ips.values())
    score, base = find_base(instructions, ips)
    if base is None:
        sys.exit("no sampled address falls in the function")
    at = {o: k for k, (o, _, _) in enumerate(instructions)}
    samples = [0] * len(instructions)
    for ip, count in ips.items():
        k = at.get(ip - base)
        if k is not None:
            samples[k] += count
    in_kernel = sum(samples)
    print(f"{name}: {len(instructions)} instructions, {instructions[-1][0] + 1} bytes, loaded at {base:#x} "
          f"({score} of the 200 hottest addresses on its instruction starts)")
    print(f"samples: {total}, in it: {in_kernel} ({100 * in_kernel / max(total, 1):.1f}%)")

    kinds = collections.Counter()
    for k, (_, mnemonic, operands) in enumerate(instructions):
        kinds[kind(mnemonic, operands)] += samples[k]
    print("\nby kind of instruction (share of the kernel's samples):")
    for what, count in kinds.most_common():
        print(f"  {100 * count / in_kernel:5.1f}%  {what}")

    ranges = lane_by_lane_loads(instructions)
    covered = set()
    for a, b in ranges:
        covered.update(range(a, b))
    lane = sum(samples[k] for k in covered)
    print(f"\nlane-by-lane loads (masked gathers made scalar): {len(ranges)} sequences in the code, "
          f"{100 * lane / in_kernel:.1f}% of the kernel's samples")

    windows = collections.Counter()
    for k, (offset, _, _) in enumerate(instructions):
        windows[offset // 1024] += samples[k]
    print("\nhottest 1 KiB windows:")
    for w, count in windows.most_common(8):
        print(f"  {w * 1024:#07x}-{(w + 1) * 1024:#07x}  {100 * count / in_kernel:5.1f}%")


if __name__ == "__main__":
    main()
