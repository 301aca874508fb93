// tva_rng_bank.sv - the PSO's xoshiro128++ lanes (RTL of hls/rng PsoRngBank).
//
// Lanes lanes (default tva_cfg_pkg::Dims); lane d serves PSO coordinate d only and starts from
// Seeds[128 d +: 128] (default tva_cfg_pkg::LaneSeeds = hls/alloc/config.hpp lane_seed_states,
// i.e. the golden PSO's lanes; keep the defaults in the design). All lanes step together:
//   words_o[32 d +: 32] = word of lane d for the current state (combinational)
//   next_i = 1 at a rising edge: every lane advances one step (one particle update, PsoRngBank::draw())
//   reseed_i = 1 at a rising edge, or rst_ni = 0: every lane reloads its seed (reseed_i has
//   priority over next_i; see tva_xoshiro128pp_lane).
`default_nettype none

// (Widths come from parameters with package defaults rather than from tva_cfg_pkg:: names in
// the port list: Verilator 5.006 -Wall reports every unused package parameter otherwise.)
module tva_rng_bank #(
  parameter int                   Lanes = tva_cfg_pkg::Dims,
  parameter logic [128*Lanes-1:0] Seeds = tva_cfg_pkg::LaneSeeds
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,
  input  logic                  reseed_i,
  input  logic                  next_i,
  output logic [32*Lanes-1:0]   words_o
);

  for (genvar d = 0; d < Lanes; d++) begin : g_lane
    tva_xoshiro128pp_lane #(
      .Seed(Seeds[128*d +: 128])
    ) u_lane (
      .clk_i,
      .rst_ni,
      .reseed_i,
      .next_i,
      .word_o(words_o[32*d +: 32])
    );
  end

endmodule

`default_nettype wire
