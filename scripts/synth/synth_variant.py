#!/usr/bin/env python3
"""Yosys synthesis of a variant of the design: the same RTL with the package generated for other
word lengths (slip-state fraction bits, coefficient width: hls/alloc/config.hpp FxConfigT) or
another swarm (particles, swarm moves, pattern-search iterations: PsoConfig through kPso).

Steps, all under --work:
  1. the RTL generator (rtl/gen) compiled with -DTVA_FX_SLIP_FRAC_BITS, -DTVA_FX_COEF_WIDTH,
     -DTVA_FX_PARTICLES, -DTVA_FX_MOVE_ITERATIONS, -DTVA_FX_PATTERN_ITERATIONS (those given) by
     the build's own compile command (build/rtl/generated/tva_gen_command.json), then run:
     generated/ holds the variant's package and ROMs (and its tva_target.json, whose
     solve_cycles is the variant's cycle model);
  2. the board's source list (build/rtl/generated/tva_board_sources.txt) with the generated files
     taken from generated/;
  3. scripts/synth/yosys_synth.py on it; its table, with "variant": {"slip_frac_bits",
     "coef_width", "particles", "iterations", "pattern", "solve_cycles"}, is the result (--json).
A variant whose cycle model exceeds the cycle budget (hls/alloc/cycle_model.hpp) does not compile.

What a variant's figures mean: the resources Yosys maps from the design's RTL for that package.
Only the chosen configuration is co-simulated against its C++ model (tests/rtl); a variant is
elaborated and synthesised, not simulated.

--elaborate-only stops after Yosys has read and elaborated the variant (hierarchy -check, proc:
seconds, not minutes); its result is {"variant", "elaborated": true, "package": {...}}.

Usage: synth_variant.py [--slip-frac-bits N] [--coef-width M] [--particles P] [--iterations I]
                        [--pattern N] --build DIR --work DIR --json FILE [--elaborate-only] [--quiet]
(every parameter not given is the build's own)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def fail(msg):
    sys.stderr.write("synth_variant.py: " + msg + "\n")
    sys.exit(2)


def run(cmd, log, what):
    with open(log, "w") as lf:
        r = subprocess.run(cmd, stdout=lf, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        fail("%s failed, see %s" % (what, log))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--slip-frac-bits", type=int, help="fraction bits of the slip state")
    ap.add_argument("--coef-width", type=int, help="width of the per-solve coefficients")
    ap.add_argument("--particles", type=int, help="PSO particles (a power of two, >= 4)")
    ap.add_argument("--iterations", type=int, help="swarm moves after the initial swarm")
    ap.add_argument("--pattern", type=int, help="pattern-search iterations")
    ap.add_argument("--build", required=True, help="the configured build folder")
    ap.add_argument("--work", required=True, help="folder for the generator, the package and the logs")
    ap.add_argument("--json", required=True, help="the variant's synthesis table to write")
    ap.add_argument("--yosys", default="yosys", help="Yosys executable")
    ap.add_argument("--elaborate-only", action="store_true",
                    help="read and elaborate the variant with Yosys, no synthesis")
    ap.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    a = ap.parse_args()
    gen_dir = os.path.join(os.path.abspath(a.build), "rtl", "generated")
    try:
        with open(os.path.join(gen_dir, "tva_target.json")) as f:
            own = json.load(f)
    except (OSError, ValueError) as e:
        fail("cannot read the build's tva_target.json (configure the build first, with the RTL): %s" % e)
    # name: (option value, the build's value, macro, valid range)
    params = {"slip_frac_bits": (a.slip_frac_bits, own["slip_frac_bits"], "TVA_FX_SLIP_FRAC_BITS", (1, 40)),
              "coef_width": (a.coef_width, own["coef_width"], "TVA_FX_COEF_WIDTH", (2, 40)),
              "particles": (a.particles, own["particles"], "TVA_FX_PARTICLES", (4, 256)),
              "iterations": (a.iterations, own["move_iterations"], "TVA_FX_MOVE_ITERATIONS", (0, 1000)),
              "pattern": (a.pattern, own["pattern_iterations"], "TVA_FX_PATTERN_ITERATIONS", (0, 1000))}
    variant, defines = {}, []
    for name, (given, build_value, macro, (lo, hi)) in params.items():
        value = build_value if given is None else given
        if not lo <= value <= hi:
            fail("--%s must be in %d .. %d" % (name.replace("_", "-"), lo, hi))
        if name == "particles" and value & (value - 1):
            fail("--particles must be a power of two")
        variant[name] = value
        defines.append("-D%s=%d" % (macro, value))
    try:
        with open(os.path.join(gen_dir, "tva_gen_command.json")) as f:
            gen_cmd = json.load(f)
        with open(os.path.join(gen_dir, "tva_board_sources.txt")) as f:
            sources = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    except (OSError, ValueError) as e:
        fail("cannot read the build's generator command or source list (configure the build "
             "first, with the RTL): %s" % e)
    work = os.path.abspath(a.work)
    out_gen = os.path.join(work, "generated")
    os.makedirs(out_gen, exist_ok=True)
    say = (lambda m: None) if a.quiet else (lambda m: sys.stderr.write("synth_variant.py: " + m + "\n"))

    say("generator for %s ..." % ", ".join("%s %d" % kv for kv in variant.items()))
    exe = os.path.join(work, "tva_gen_rtl_cfg_variant")
    run([gen_cmd["compiler"], *gen_cmd["flags"], *defines, *gen_cmd["sources"], "-o", exe],
        os.path.join(work, "generator_build.log"), "compiling the generator")
    run([exe, out_gen], os.path.join(work, "generator.log"), "the generator")
    with open(os.path.join(out_gen, "tva_target.json")) as f:
        target = json.load(f)
    variant["solve_cycles"] = target["solve_cycles"]

    # The board's sources with the generated ones (package, ROMs) from the variant's folder.
    prefix = gen_dir + os.sep
    variant_sources = [os.path.join(out_gen, s[len(prefix):]) if s.startswith(prefix) else s
                       for s in sources]
    missing = [s for s in variant_sources if not os.path.isfile(s)]
    if missing:
        fail("the variant's generator did not write " + ", ".join(missing))
    src_list = os.path.join(work, "sources.txt")
    with open(src_list, "w") as f:
        f.write("\n".join(variant_sources) + "\n")

    if a.elaborate_only:
        say("Yosys elaboration ...")
        run([a.yosys, "-q", "-p", "read_verilog -sv -I%s %s; hierarchy -check -top %s; proc"
             % (out_gen, " ".join(variant_sources), target["board_top"])],
            os.path.join(work, "elaborate.log"), "Yosys elaboration")
        res = {"variant": variant, "elaborated": True,
               "package": {k: target[k] for k in ("slip_frac_bits", "coef_width", "particles",
                                                  "move_iterations", "pattern_iterations",
                                                  "solve_cycles")}}
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)
        return 0
    say("Yosys synthesis (several minutes) ...")
    with tempfile.TemporaryDirectory(dir=work) as tmp:
        table = os.path.join(tmp, "synthesis.json")
        cmd = [sys.executable, os.path.join(HERE, "yosys_synth.py"), "--sources", src_list,
               "--gen", out_gen, "--work", os.path.join(work, "yosys"), "--json", table,
               "--yosys", a.yosys]
        if a.quiet:
            cmd.append("--quiet")
        r = subprocess.run(cmd)
        if r.returncode != 0:
            fail("yosys_synth.py failed on the variant (logs in %s)" % os.path.join(work, "yosys"))
        with open(table) as f:
            syn = json.load(f)
    syn["variant"] = variant
    with open(a.json, "w") as f:
        json.dump(syn, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
