#!/usr/bin/env python3
"""Self-test of check_rtl_hierarchy.py on temporary fixture folders: a design whose every module
is reached from its top passes; a module no other module instantiates, and a module only that
dead module instantiates, fail the check and are named; a top that is not defined is a usage
error. So the check on rtl/ (ctest rtl_hierarchy) can fail."""
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
CHECK = HERE / "check_rtl_hierarchy.py"

TOP = """// a comment naming fx_orphan u_x (); must not count as an instance
module fx_top (input logic a_i, output logic y_o);
  logic m;
  fx_mid #(.W(1)) u_mid (.a_i(a_i), .y_o(m));
  fx_leaf u_leaf [1:0] (.a_i(m), .y_o(y_o));
endmodule
"""
MID = """module fx_mid #(parameter int W = 1) (input logic [W-1:0] a_i, output logic [W-1:0] y_o);
  fx_rom u_rom (.addr_i(a_i), .data_o(y_o));  // generated elsewhere: not checked
endmodule
"""
LEAF = "module fx_leaf (input logic a_i, output logic y_o);\n  assign y_o = a_i;\nendmodule\n"
ORPHAN = """module fx_orphan (input logic a_i, output logic y_o);
  fx_chained u_c (.a_i, .y_o);
endmodule
"""
CHAINED = "module fx_chained (input logic a_i, output logic y_o);\n  assign y_o = ~a_i;\nendmodule\n"


def run(folder, *args):
    r = subprocess.run([sys.executable, str(CHECK), "--rtl", str(folder), *args],
                       capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def main():
    failures = []

    def expect(cond, what, out):
        if not cond:
            failures.append("%s\n--- output:\n%s" % (what, out))

    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        (d / "sub").mkdir()
        (d / "fx_top.sv").write_text(TOP)
        (d / "sub" / "fx_mid.sv").write_text(MID)
        (d / "sub" / "fx_leaf.sv").write_text(LEAF)
        rc, out = run(d, "--top", "fx_top")
        expect(rc == 0, "a design reached from its top must pass (rc %d)" % rc, out)

        (d / "sub" / "fx_orphan.sv").write_text(ORPHAN)
        (d / "fx_chained.sv").write_text(CHAINED)
        rc, out = run(d, "--top", "fx_top")
        expect(rc == 1, "an uninstantiated module must fail the check (rc %d)" % rc, out)
        expect("module fx_orphan is instantiated by no module" in out, "fx_orphan must be named", out)
        expect("module fx_chained is instantiated only by fx_orphan" in out,
               "a module only a dead module instantiates must be named", out)
        expect("fx_leaf" not in out.replace("tops fx_top", ""), "a used module must not be named", out)

        rc, out = run(d, "--top", "fx_top", "--top", "fx_orphan")
        expect(rc == 0, "a module listed as a top is part of the design (rc %d)" % rc, out)

        (d / "target.json").write_text('{"board_top": "fx_top", "core_top": "fx_mid"}\n')
        rc, out = run(d, "--target", str(d / "target.json"))
        expect(rc == 1 and "fx_orphan" in out, "the top from tva_target.json (board_top) (rc %d)" % rc, out)

        rc, out = run(d, "--top", "fx_missing")
        expect(rc == 2, "an undefined top is a usage error (rc %d)" % rc, out)

    for f in failures:
        print("FAIL:", f)
    print("test_check_rtl_hierarchy: %d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
