// tva_eval_delay.sv - N register stages of a W-bit datapath word (no reset: datapath only).
// d_i sampled at edge k is at q_o after edge k + N - 1 (N >= 1).
`default_nettype none

module tva_eval_delay #(
  parameter int W = 1,
  parameter int N = 1
) (
  input  logic         clk_i,
  input  logic [W-1:0] d_i,
  output logic [W-1:0] q_o
);
  if (N < 1) begin : g_bad_n
    $error("tva_eval_delay: N must be at least 1");
  end
  logic [N*W-1:0] pipe_q;
  if (N == 1) begin : g_one
    always_ff @(posedge clk_i) pipe_q <= d_i;
  end else begin : g_many
    always_ff @(posedge clk_i) pipe_q <= {pipe_q[(N-1)*W-1:0], d_i};
  end
  assign q_o = pipe_q[N*W-1 -: W];
endmodule

`default_nettype wire
