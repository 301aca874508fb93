#!/usr/bin/env python3
"""Yosys synthesis of a word-length variant of the design: the same RTL with the package of
another slip-state fraction width and coefficient width (hls/alloc/config.hpp FxConfigT).

Steps, all under --work:
  1. the RTL generator (rtl/gen) compiled with -DTVA_FX_SLIP_FRAC_BITS=N -DTVA_FX_COEF_WIDTH=M
     by the build's own compile command (build/rtl/generated/tva_gen_command.json), then run:
     generated/ holds the variant's package and ROMs;
  2. the board's source list (build/rtl/generated/tva_board_sources.txt) with the generated files
     taken from generated/;
  3. scripts/synth/yosys_synth.py on it; its table, with "variant": {"slip_frac_bits",
     "coef_width"}, is the result (--json).

What a variant's figures mean: the resources Yosys maps from the design's RTL at that word length.
Only the chosen configuration is co-simulated against its C++ model (tests/rtl); a variant is
elaborated and synthesised, not simulated.

--elaborate-only stops after Yosys has read and elaborated the variant (hierarchy -check, proc:
seconds, not minutes); its result is {"variant", "elaborated": true, "package": {...}}.

Usage: synth_variant.py --slip-frac-bits N --coef-width M --build DIR --work DIR --json FILE
                        [--elaborate-only] [--quiet]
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
    ap.add_argument("--slip-frac-bits", type=int, required=True, help="fraction bits of the slip state")
    ap.add_argument("--coef-width", type=int, required=True, help="width of the per-solve coefficients")
    ap.add_argument("--build", required=True, help="the configured build folder")
    ap.add_argument("--work", required=True, help="folder for the generator, the package and the logs")
    ap.add_argument("--json", required=True, help="the variant's synthesis table to write")
    ap.add_argument("--yosys", default="yosys", help="Yosys executable")
    ap.add_argument("--elaborate-only", action="store_true",
                    help="read and elaborate the variant with Yosys, no synthesis")
    ap.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    a = ap.parse_args()
    if not 1 <= a.slip_frac_bits <= 40 or not 2 <= a.coef_width <= 40:
        fail("--slip-frac-bits must be in 1 .. 40 and --coef-width in 2 .. 40")
    gen_dir = os.path.join(os.path.abspath(a.build), "rtl", "generated")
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

    say("generator for slip_frac_bits %d, coef_width %d ..." % (a.slip_frac_bits, a.coef_width))
    exe = os.path.join(work, "tva_gen_rtl_cfg_variant")
    run([gen_cmd["compiler"], *gen_cmd["flags"], "-DTVA_FX_SLIP_FRAC_BITS=%d" % a.slip_frac_bits,
         "-DTVA_FX_COEF_WIDTH=%d" % a.coef_width, *gen_cmd["sources"], "-o", exe],
        os.path.join(work, "generator_build.log"), "compiling the generator")
    run([exe, out_gen], os.path.join(work, "generator.log"), "the generator")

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
        top = json.load(open(os.path.join(out_gen, "tva_target.json")))
        run([a.yosys, "-q", "-p", "read_verilog -sv -I%s %s; hierarchy -check -top %s; proc"
             % (out_gen, " ".join(variant_sources), top["board_top"])],
            os.path.join(work, "elaborate.log"), "Yosys elaboration")
        res = {"variant": {"slip_frac_bits": a.slip_frac_bits, "coef_width": a.coef_width},
               "elaborated": True,
               "package": {k: top[k] for k in ("slip_frac_bits", "coef_width", "solve_cycles")}}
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
    syn["variant"] = {"slip_frac_bits": a.slip_frac_bits, "coef_width": a.coef_width}
    with open(a.json, "w") as f:
        json.dump(syn, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
