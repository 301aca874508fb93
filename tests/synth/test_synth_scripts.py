#!/usr/bin/env python3
"""Tests of the synthesis table (scripts/synth/): the logic-level count on hand-built netlists,
the table of a fixture block of known structure synthesised by Yosys, and the report merge.

    test_synth_scripts.py --repo DIR --gen DIR [--yosys EXE]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ARGS = None


def lut(name, ins, out, typ="MISTRAL_ALUT4"):
    conns = {p: [b] for p, b in zip("ABCDEF", ins)}
    conns["Q"] = [out]
    dirs = {p: "input" for p in conns}
    dirs["Q"] = "output"
    return name, {"type": typ, "port_directions": dirs, "connections": conns}


def arith(name, a, ci, so, co):
    conns = {"A": [a], "B": ["0"], "C": ["0"], "D0": ["0"], "D1": ["0"], "CI": [ci], "SO": [so],
             "CO": [co]}
    dirs = {p: "input" for p in conns}
    dirs["SO"] = dirs["CO"] = "output"
    return name, {"type": "MISTRAL_ALUT_ARITH", "port_directions": dirs, "connections": conns}


def ff(name, d, q):
    return name, {"type": "MISTRAL_FF", "port_directions": {"DATAIN": "input", "Q": "output"},
                  "connections": {"DATAIN": [d], "Q": [q]}}


class LogicDepth(unittest.TestCase):
    def setUp(self):
        sys.path.insert(0, os.path.join(ARGS.repo, "scripts", "synth"))
        import logic_depth
        self.ld = logic_depth

    def test_lut_chain_between_registers(self):
        # FF(q=1) -> LUT -> LUT -> LUT -> FF: three levels; a side path of one LUT is shorter.
        cells = dict([ff("f0", 10, 1), lut("l1", [1], 2), lut("l2", [2], 3), lut("l3", [3, 1], 4),
                      ff("f1", 4, 11), lut("s1", [1], 5), ff("f2", 5, 12)])
        self.assertEqual(self.ld.module_depth({"cells": cells}), 3)

    def test_carry_chain_counts_its_entry_only(self):
        # A 10-bit ripple: every bit's data input enters once, the carry runs CI -> CO for free:
        # one level for the adder, plus the LUT that feeds bit 0.
        cells = dict([lut("l0", [1], 2)])
        ci = "0"
        for k in range(10):
            co = 100 + k
            cells.update([arith("a%d" % k, 2 if k == 0 else 50 + k, ci, 200 + k, co)])
            ci = co
        self.assertEqual(self.ld.module_depth({"cells": cells}), 2)

    def test_combinational_loop_is_an_error(self):
        cells = dict([lut("l1", [2], 1), lut("l2", [1], 2)])
        with self.assertRaises(ValueError):
            self.ld.module_depth({"cells": cells})


@unittest.skipIf(shutil.which("yosys") is None, "Yosys not installed")
class YosysTable(unittest.TestCase):
    def test_fixture_block_of_known_structure(self):
        with tempfile.TemporaryDirectory() as tmp:
            srcs = os.path.join(tmp, "srcs.txt")
            with open(srcs, "w") as f:
                f.write(os.path.join(ARGS.repo, "tests", "synth", "fixture_mul_ram.sv") + "\n")
            out = os.path.join(tmp, "synthesis.json")
            r = subprocess.run([sys.executable, os.path.join(ARGS.repo, "scripts", "synth", "yosys_synth.py"),
                                "--sources", srcs, "--gen", ARGS.gen, "--top", "fixture_top",
                                "--core", "fixture_leaf", "--out", out, "--work", tmp],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out) as f:
                syn = json.load(f)
        rows = {b["block"]: b for b in syn["blocks"]}
        self.assertEqual([b["block"] for b in syn["blocks"]], ["fixture_top", "fixture_leaf"])
        top, leaf = rows["fixture_top"], rows["fixture_leaf"]
        self.assertEqual(leaf["instances"], 2)
        self.assertEqual(leaf["parent"], "fixture_top")
        # 2 x (20 + 20 input registers, 40 product bits, 8 read-data bits)
        self.assertEqual(top["ff"], 2 * (20 + 20 + 40 + 8))
        # a 20 x 20 product: Yosys's 27x27 cell, Stratix III's 36x36 mode = four 18x18 each
        self.assertEqual(leaf["mul18"], 8.0)
        self.assertEqual(top["dsp_cells"], {"MISTRAL_MUL27X27": 2})
        self.assertEqual(top["bram_bits"], 2 * 16 * 8)
        # register -> DSP -> register: one level
        self.assertEqual(top["logic_depth"], 1)
        self.assertEqual(syn["core"], "fixture_leaf")
        self.assertEqual(syn["mul18"], leaf["mul18"])

    def test_missing_source_is_reported(self):
        with tempfile.TemporaryDirectory() as tmp:
            srcs = os.path.join(tmp, "srcs.txt")
            with open(srcs, "w") as f:
                f.write(os.path.join(tmp, "nowhere.sv") + "\n")
            r = subprocess.run([sys.executable, os.path.join(ARGS.repo, "scripts", "synth", "yosys_synth.py"),
                                "--sources", srcs, "--gen", ARGS.gen, "--out", os.path.join(tmp, "o.json")],
                               capture_output=True, text=True)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("nowhere.sv", r.stderr)


class MergeSynth(unittest.TestCase):
    def run_merge(self, tmp, with_synth):
        report = {"rtl": {"cycles_per_solve": 1850},
                  "link": {"baud": 921600, "frame_time_us": 325.5, "response_frame_time_us": 162.8,
                           "loop_latency_us": 490.2, "loop_latency_us_max": 587.4,
                           "share_of_control_period_pct": 4.9, "control_period_us": 10000,
                           "rates": [{"baud": 115200, "frame_time_us": 2604.2,
                                      "response_frame_time_us": 1302.1, "loop_latency_us": 3901.8,
                                      "loop_latency_us_max": 4683.0,
                                      "share_of_control_period_pct": 39.0}]}}
        with open(os.path.join(tmp, "report.json"), "w") as f:
            json.dump(report, f)
        with open(os.path.join(tmp, "report.md"), "w") as f:
            f.write("# report\n")
        syn = {"tool": "yosys", "top": "tva_board_top", "core": "tva_pso_mpc", "wall_s": 1.0,
               "blocks": [{"block": "tva_board_top", "parent": None, "instances": 1, "lut6": 1000,
                           "ff": 500, "mul18": 10.0, "bram_bits": 64, "logic_depth": 9},
                          {"block": "tva_pso_mpc", "parent": "tva_board_top", "instances": 1,
                           "lut6": 900, "ff": 400, "mul18": 10.0, "bram_bits": 64, "logic_depth": 9}]}
        args = ["--report", tmp, "--target", os.path.join(ARGS.gen, "tva_target.json")]
        if with_synth:
            with open(os.path.join(tmp, "synthesis.json"), "w") as f:
                json.dump(syn, f)
            args += ["--synth", os.path.join(tmp, "synthesis.json")]
        r = subprocess.run([sys.executable, os.path.join(ARGS.repo, "scripts", "synth", "merge_synth.py")] + args,
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(tmp, "report.json")) as f:
            rep = json.load(f)
        with open(os.path.join(tmp, "report.md")) as f:
            md = f.read()
        return rep, md

    def test_paper_and_synthesis_keys(self):
        with open(os.path.join(ARGS.gen, "tva_target.json")) as f:
            target = json.load(f)
        with tempfile.TemporaryDirectory() as tmp:
            rep, md = self.run_merge(tmp, True)
        self.assertEqual(rep["paper"]["cycles"], 344741)
        self.assertAlmostEqual(rep["paper"]["time_ms"], 6.894820, places=9)
        self.assertEqual(rep["paper"]["luts"], 62939)
        for k in ("tool", "lut6", "ff", "mul18", "bram_bits", "logic_depth"):
            self.assertIn(k, rep["synthesis"])
        self.assertIn("## Synthesis (Yosys)", md)
        self.assertIn("## Against the paper (Table 3)", md)
        self.assertIn("| 115,200 |", md)
        self.assertIn("| 921,600 |", md)
        # the cycle ratio is the paper's over the model's, from the generated target
        self.assertIn("%dx fewer" % round(344741 / target["solve_cycles"]), md)

    def test_without_synthesis_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            rep, md = self.run_merge(tmp, False)
        self.assertNotIn("synthesis", rep)
        self.assertIn("paper", rep)
        self.assertNotIn("## Synthesis (Yosys)", md)

    def test_bad_target_fails_clearly(self):
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "report.json"), "w") as f:
                f.write("{}")
            with open(os.path.join(tmp, "report.md"), "w") as f:
                f.write("")
            r = subprocess.run([sys.executable, os.path.join(ARGS.repo, "scripts", "synth", "merge_synth.py"),
                                "--report", tmp, "--target", os.path.join(tmp, "missing.json")],
                               capture_output=True, text=True)
        self.assertEqual(r.returncode, 1)
        self.assertIn("missing.json", r.stderr)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repo", required=True)
    ap.add_argument("--gen", required=True)
    ARGS, rest = ap.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
