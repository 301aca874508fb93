// tva_xoshiro128pp_lane.sv - one xoshiro128++ generator (128 state flip-flops), one step per clock.
//
// RTL of hls/rng/xoshiro128pp.hpp Xoshiro128ppHw, whose next() is one clock: it returns the
// scrambled word of the CURRENT state and the state register loads the next-state function at the
// same edge (golden Xoshiro128pp::next() has the same convention: result first, then the update).
//   word_o   = rotl(s0 + s3, 7) + s0 of the current state (combinational: two 32-bit adders,
//              the rotation is wiring)
//   next_i   = 1 at a rising edge: the state advances one step (word_o then shows the next word)
//   reseed_i = 1 at a rising edge: the state loads Seed (synchronous, priority over next_i)
//   rst_ni   = 0: the state loads Seed (asynchronous assert, rtl/README.md reset policy)
// Seed is {s3, s2, s1, s0}, s0 in bits 31:0 (the layout of tva_cfg_pkg::LaneSeeds); it must not
// be all zero (a fixed point of the generator; the golden splitmix64 seeding never gives it).
// The default is lane 0 of the PSO.
`default_nettype none

module tva_xoshiro128pp_lane #(
  parameter logic [127:0] Seed = tva_cfg_pkg::LaneSeeds[127:0]
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        reseed_i,
  input  logic        next_i,
  output logic [31:0] word_o
);

  logic [31:0] s0_q, s1_q, s2_q, s3_q;
  logic [31:0] s0_d, s1_d, s2_d, s3_d;
  logic [31:0] sum;
  logic [31:0] t;

  // Output scrambler: rotl(s0 + s3, 7) + s0, additions modulo 2^32.
  assign sum    = s0_q + s3_q;
  assign word_o = {sum[24:0], sum[31:25]} + s0_q;

  // Next state, each word a function of the old state only (golden next()'s six in-place steps
  // expanded, as in Xoshiro128ppHw::next()):
  //   s0' = s0 ^ s1 ^ s3   s1' = s0 ^ s1 ^ s2   s2' = s0 ^ s2 ^ (s1 << 9)   s3' = rotl(s1 ^ s3, 11)
  assign t = s1_q << 9;
  always_comb begin
    s0_d = s0_q;
    s1_d = s1_q;
    s2_d = s2_q;
    s3_d = s3_q;
    if (reseed_i) begin
      s0_d = Seed[31:0];
      s1_d = Seed[63:32];
      s2_d = Seed[95:64];
      s3_d = Seed[127:96];
    end else if (next_i) begin
      s0_d = s0_q ^ s1_q ^ s3_q;
      s1_d = s0_q ^ s1_q ^ s2_q;
      s2_d = s0_q ^ s2_q ^ t;
      s3_d = {s1_q[20:0] ^ s3_q[20:0], s1_q[31:21] ^ s3_q[31:21]};
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s0_q <= Seed[31:0];
      s1_q <= Seed[63:32];
      s2_q <= Seed[95:64];
      s3_q <= Seed[127:96];
    end else begin
      s0_q <= s0_d;
      s1_q <= s1_d;
      s2_q <= s2_d;
      s3_q <= s3_d;
    end
  end

endmodule

`default_nettype wire
