// tva_delay.sv - N-stage delay line of a W-bit datapath word (N = 0: a wire). Aligns
// values with the outputs of pipelined units (the evaluator, tva_pso_eval). Datapath
// registers: not reset (rtl/README.md).
`default_nettype none

module tva_delay #(
  parameter int W = 1,
  parameter int N = 1
) (
  input  logic         clk_i,
  input  logic [W-1:0] d_i,
  output logic [W-1:0] q_o
);
  if (N == 0) begin : g_wire
    logic unused_clk;  // no register for N = 0
    assign unused_clk = clk_i;
    assign q_o = d_i;
  end else if (N == 1) begin : g_one
    logic [W-1:0] q_q;
    always_ff @(posedge clk_i) q_q <= d_i;
    assign q_o = q_q;
  end else begin : g_line
    // Stage k at bits [k*W +: W]; stage N-1 is the output.
    logic [N*W-1:0] line_q;
    always_ff @(posedge clk_i) line_q <= {line_q[(N-1)*W-1:0], d_i};
    assign q_o = line_q[(N-1)*W +: W];
  end
endmodule

`default_nettype wire
