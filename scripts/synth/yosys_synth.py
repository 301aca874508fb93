#!/usr/bin/env python3
"""Synthesis table of the RTL with Yosys: six-input LUTs, flip-flops, 18x18 multipliers, block-RAM
bits and logic depth of the board top level and of every block below it.

Flow (Yosys 0.23, Debian): `synth_intel_alm -family cyclonev -noflatten` on the board top level.
Yosys has no Stratix family; Cyclone V's ALMs (fracturable six-input LUTs, two registers) and its
18x18/27x27 DSP modes are the nearest Intel stand-in for Stratix III's ALMs and 18x18 DSP
multipliers. The hierarchy is kept so that one run gives every block's figures.

Columns (see scripts/synth/README.md):
  lut6        combinational cells: MISTRAL_ALUT2..6, MISTRAL_NOT and MISTRAL_ALUT_ARITH (adder
              bits); each is at most one six-input LUT of an ALM
  ff          MISTRAL_FF
  mul18       18x18 multipliers of Stratix III DSP blocks, from every product ($mul cell) of the
              design before mapping, by its operand widths (stratix3_mul18()): both operands of at
              most 9 bits 0.5 (9x9 mode), of at most 18 bits 1 (18x18 mode; the DSP takes the
              sign per operand, so an unsigned factor zero-extended into a signed product counts
              its own width), of at most 36 bits 4 (36x36 mode, four 18x18 multipliers), wider
              ones as 36x36 tiles. "dsp_cells" lists what Yosys mapped for Cyclone V
              (MISTRAL_MUL9X9 / 18X18 / 27X27) for comparison.
  bram_bits   bits of the memories mapped to block RAM (M10K) or LUT RAM (MLAB): width x depth of
              each inferred memory, counted before mapping
  logic_depth logic levels of the longest path inside the block (logic_depth.py: a LUT, an entry
              into an adder's carry chain, a DSP multiplier count one level each; the carry chain
              itself none); paths start and end at registers, memories, ports and the block's
              submodule instances. The board top's row also gives "logic_depth_flat", measured
              on the flattened netlist: register to register across the whole design.
Figures of a block include the blocks below it (instances counted by the hierarchy).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

import logic_depth

LUT_CELLS = ("MISTRAL_ALUT2", "MISTRAL_ALUT3", "MISTRAL_ALUT4", "MISTRAL_ALUT5", "MISTRAL_ALUT6",
             "MISTRAL_NOT", "MISTRAL_ALUT_ARITH")
FF_CELLS = ("MISTRAL_FF",)
DSP_CELLS = ("MISTRAL_MUL18X18", "MISTRAL_MUL27X27", "MISTRAL_MUL9X9")


def say(msg):
    sys.stderr.write("yosys_synth.py: " + msg)


def fail(msg):
    sys.stderr.write("yosys_synth.py: " + msg + "\n")
    sys.exit(2)


def read_sources(path):
    try:
        with open(path) as f:
            srcs = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    except OSError as e:
        fail("cannot read the source list %s: %s" % (path, e))
    missing = [s for s in srcs if not os.path.isfile(s)]
    if missing:
        fail("source files missing (configure the build first): " + ", ".join(missing))
    if not srcs:
        fail("the source list %s is empty" % path)
    return srcs


def run_yosys(yosys, script, log, what):
    t0 = time.time()
    with open(log, "w") as lf:
        r = subprocess.run([yosys, "-q", "-l", log + ".full", "-p", script], stdout=lf,
                           stderr=subprocess.STDOUT)
    if r.returncode != 0:
        fail("Yosys failed (%s), see %s" % (what, log + ".full"))
    return time.time() - t0


def strip(name):
    return name[1:] if name.startswith("\\") else name


def hier_counts(modules, top, memo):
    """Cell counts of `top` including its instances (by type), recursively."""
    if top in memo:
        return memo[top]
    own = modules[top]["num_cells_by_type"]
    total = {}
    for typ, n in own.items():
        t = strip(typ)
        if t in modules:
            for k, v in hier_counts(modules, t, memo).items():
                total[k] = total.get(k, 0) + n * v
        else:
            total[t] = total.get(t, 0) + n
    memo[top] = total
    return total


def plain(mod):
    """Plain module name of a (possibly parameterised) module: $paramod$<hash>\\name or
    $paramod\\name\\P=... -> name."""
    m = re.match(r"^\$paramod\$[0-9a-f]+\\(.+)$", mod)
    if m:
        return m.group(1)
    m = re.match(r"^\$paramod\\([^\\]+)\\", mod)
    if m:
        return m.group(1)
    return mod


def operand_width(bits, signed):
    """Width a DSP needs for one operand: constant-zero top bits of an unsigned operand and
    repeated sign bits of a signed one do not count; a signed operand whose top bit is a
    constant 0 is an unsigned one (the DSP's per-operand sign control)."""
    b = list(bits)
    if signed:
        while len(b) > 1 and b[-1] == b[-2]:
            b.pop()
        if b and b[-1] == "0":
            signed = False
    if not signed:
        while b and b[-1] == "0":
            b.pop()
    return max(len(b), 1)


def stratix3_mul18(wa, wb):
    """18x18 multipliers of Stratix III DSP blocks for a wa x wb product."""
    w = max(wa, wb)
    if w <= 9:
        return 0.5
    if w <= 18:
        return 1.0
    if w <= 36:
        return 4.0
    return 4.0 * -(-wa // 36) * -(-wb // 36)


def own_premap(cells):
    """Memory bits and Stratix III multipliers of one module's own cells (unmapped netlist)."""
    bits, mul = 0, 0.0
    for cell in cells.values():
        t = cell["type"]
        p = cell.get("parameters", {})
        if t.startswith("$mem"):
            bits += int(p["WIDTH"], 2) * int(p["SIZE"], 2)
        elif t == "$mul":
            c = cell["connections"]
            # Products by constants count too: Quartus maps them to DSP blocks as well.
            wa = operand_width(c["A"], int(p["A_SIGNED"], 2) == 1)
            wb = operand_width(c["B"], int(p["B_SIGNED"], 2) == 1)
            mul += stratix3_mul18(wa, wb)
    return bits, mul


def premap_hier(mem_cells, mod, memo):
    """(memory bits, Stratix III multipliers) of `mod` and its instances."""
    if mod in memo:
        return memo[mod]
    bits, mul = own_premap(mem_cells.get(mod, {}))
    for cell in mem_cells.get(mod, {}).values():
        t = strip(cell["type"])
        if t in mem_cells:
            b, m = premap_hier(mem_cells, t, memo)
            bits += b
            mul += m
    memo[mod] = (bits, mul)
    return bits, mul


def instances_below(modules, top):
    """Every module reachable from top (top included)."""
    seen, todo = [], [top]
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.append(m)
        for typ in modules[m]["num_cells_by_type"]:
            t = strip(typ)
            if t in modules:
                todo.append(t)
    return seen


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sources", required=True,
                    help="file with the board's SystemVerilog sources, one per line, package first "
                         "(the build writes build/rtl/generated/tva_board_sources.txt)")
    ap.add_argument("--gen", required=True, help="generated RTL folder (build/rtl/generated)")
    ap.add_argument("--top", default=None, help="top module (default: board_top of tva_target.json)")
    ap.add_argument("--core", default=None,
                    help="block held to the budget (default: core_top of tva_target.json)")
    ap.add_argument("--out", "--json", dest="out", required=True,
                    help="JSON table to write (--json: the campaign runner's name for it)")
    ap.add_argument("--work", default=None, help="folder for the Yosys logs (default: next to --out)")
    ap.add_argument("--yosys", default="yosys", help="Yosys executable")
    ap.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    args = ap.parse_args()
    global say
    if args.quiet:
        say = lambda msg: None  # noqa: E731

    target_path = os.path.join(args.gen, "tva_target.json")
    try:
        with open(target_path) as f:
            target = json.load(f)
    except (OSError, ValueError) as e:
        fail("cannot read %s (configure the build first): %s" % (target_path, e))
    top = args.top or target["board_top"]
    srcs = read_sources(args.sources)
    work = args.work or os.path.join(os.path.dirname(os.path.abspath(args.out)), "yosys")
    os.makedirs(work, exist_ok=True)
    read = "read_verilog -sv -I%s %s; " % (args.gen, " ".join(srcs))

    # ---- before mapping: memories (width x depth) and products ($mul) of every module
    mem_json = os.path.join(work, "memories.json")
    say("memories and products of %s ...\n" % top)
    run_yosys(args.yosys, read + "hierarchy -check -top %s; proc; opt -fast; wreduce; opt_clean; memory -nomap; "
              "write_json %s" % (top, mem_json), os.path.join(work, "memories.log"), "memories")
    with open(mem_json) as f:
        netlist = json.load(f)
    mem_cells = {strip(k): v.get("cells", {}) for k, v in netlist["modules"].items()}

    # ---- synthesis, hierarchy kept; then the depth of each module with its cut cells removed
    stat_json = os.path.join(work, "stat.json")
    hier_json = os.path.join(work, "mapped_hier.json")
    flat_json = os.path.join(work, "mapped_flat.json")
    say("synth_intel_alm -family cyclonev on %s (several minutes) ...\n" % top)
    secs = run_yosys(args.yosys, read + "synth_intel_alm -family cyclonev -noflatten -top %s; "
                     "tee -q -o %s stat -json; write_json %s; flatten; write_json %s" %
                     (top, stat_json, hier_json, flat_json),
                     os.path.join(work, "synth.log"), "synthesis")
    with open(stat_json) as f:
        text = f.read()
    # Yosys 0.23 prints the hierarchy as text inside the "design" object of `stat -json` when the
    # design has a top: decode only the "modules" object.
    try:
        at = text.index("{", text.index('"modules"'))
        raw_modules, _ = json.JSONDecoder().raw_decode(text, at)
    except ValueError as e:
        fail("cannot parse %s: %s" % (stat_json, e))
    modules = {strip(k): v for k, v in raw_modules.items()}
    say("logic levels ...\n")
    with open(hier_json) as f:
        depth = {strip(k): v for k, v in logic_depth.netlist_depths(json.load(f)).items()}
    with open(flat_json) as f:
        flat = json.load(f)
    flat_depth = logic_depth.module_depth(flat["modules"][top])
    del flat

    # Instances: children[m] = {child: count}; inst(m) = sum over parents of inst(p) x count.
    children = {m: {strip(t): n for t, n in v["num_cells_by_type"].items() if strip(t) in modules}
                for m, v in modules.items()}
    reach = instances_below(modules, top)
    inst_memo = {top: 1}

    def inst(m):
        if m not in inst_memo:
            inst_memo[m] = sum(inst(p) * children[p][m] for p in reach if m in children[p])
        return inst_memo[m]

    # Blocks by plain name, in hierarchy order (depth first from the top); a block instantiated
    # under several different blocks (a shared unit such as tva_fx_quant) is listed after the
    # tree with parent None and "used_in".
    parents = {}
    for p in reach:
        for c in children[p]:
            parents.setdefault(plain(c), set()).add(plain(p))
    memo = {}
    premap_memo = {}
    rows = {}
    for mod in reach:
        cnt = hier_counts(modules, mod, memo)
        below = instances_below(modules, mod)
        name = plain(mod)
        ps = sorted(parents.get(name, []))
        r = rows.setdefault(name, {"block": name, "parent": ps[0] if len(ps) == 1 else None,
                                   "instances": 0, "lut6": 0, "ff": 0, "mul18": 0.0,
                                   "bram_bits": 0, "logic_depth": 0, "dsp_cells": {}})
        if len(ps) > 1:
            r["used_in"] = ps
        k = inst(mod)
        r["instances"] += k
        r["lut6"] += k * sum(cnt.get(c, 0) for c in LUT_CELLS)
        r["ff"] += k * sum(cnt.get(c, 0) for c in FF_CELLS)
        for c in DSP_CELLS:
            if cnt.get(c, 0):
                r["dsp_cells"][c] = r["dsp_cells"].get(c, 0) + k * cnt[c]
        bits, mul = premap_hier(mem_cells, mod, premap_memo)
        r["bram_bits"] += k * bits
        r["mul18"] += k * mul
        r["logic_depth"] = max(r["logic_depth"], max([depth.get(b, 0) for b in below] or [0]))
    ordered = []

    def visit(name):
        ordered.append(rows[name])
        kids = sorted({plain(c) for m in reach if plain(m) == name for c in children[m]})
        for kid in kids:
            if rows[kid]["parent"] == name and rows[kid] not in ordered:
                visit(kid)

    visit(plain(top))
    ordered += [r for r in rows.values() if r not in ordered]
    rows = ordered
    rows[0]["logic_depth_flat"] = flat_depth
    core_name = args.core or target["core_top"]
    core = next((r for r in rows if r["block"] == core_name), None)
    if core is None:
        fail("the core %s is not in the hierarchy of %s" % (core_name, top))
    out = {"tool": "yosys 0.23 synth_intel_alm -family cyclonev -noflatten", "top": top,
           "core": core_name, "wall_s": round(secs, 1),
           "lut6": core["lut6"], "ff": core["ff"], "mul18": core["mul18"],
           "bram_bits": core["bram_bits"], "logic_depth": core["logic_depth"],
           "logic_depth_flat": flat_depth,
           "budget": {"lut6": target["budget_lut6"], "mul18": target["budget_mul18"]},
           "device": {"device": target["device"], "aluts": target["device_aluts"],
                      "registers": target["device_registers"],
                      "block_ram_bits": target["device_block_ram_bits"],
                      "mul18": target["device_mul18"]},
           "blocks": rows}
    with open(args.out, "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
