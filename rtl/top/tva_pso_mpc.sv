// tva_pso_mpc.sv - the PSO-MPC torque allocator: one solve per request.
//
// Data flow: request ports -> tva_setup (per-solve model registers) -> tva_swarm (initial swarm,
// MoveIterations swarm moves and PatternIterations pattern-search iterations of Particles
// particles, half a horizon step of a particle per clock through the evaluator, random words
// from tva_rng_bank) -> four torque commands. Equal bit for bit to the C simulation
// hls::PsoMpcT<FxConfig>::run() (hls/alloc/pso_mpc.hpp); state carried between solves: the nine
// random lanes and the previous best plan (warm start), both forgotten by clear_i or reset
// (PsoMpcT::reset()).
//
// Handshake: a request is taken at a rising edge with req_valid_i = 1 and req_ready_o = 1 (that
// edge counts as cycle 1); resp_valid_o pulses for one cycle after edge
// tva_cfg_pkg::SolveCycles (hls::solve_cycles()), with tc_o and status_o valid from then until
// the next response. status_o is known earlier: status_valid_o pulses after edge
// tva_cfg_pkg::SetupCycles (the set-up's end), and status_o holds from then until the next
// request is taken, so a response can start its status while the swarm runs. Requests offered while a solve runs are not taken (req_ready_o = 0); in the
// cycle of resp_valid_o the next request may already be taken.
// Trace: iter_valid_o pulses once per iteration (0 .. Iterations) with that iteration's global
// best particle and cost (PsoMpcT::trace_gbest / trace_gbest_cost).
`default_nettype none

module tva_pso_mpc (
  input  logic                                                clk_i,
  input  logic                                                rst_ni,
  input  logic                                                clear_i,
  // request
  input  logic                                                req_valid_i,
  output logic                                                req_ready_o,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::KappaW-1:0]  kappa_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::FzW-1:0]     fz_i,
  input  logic [tva_cfg_pkg::MuW-1:0]                         mu_i,
  input  logic [tva_cfg_pkg::SpeedW-1:0]                      v_i,
  input  logic [tva_cfg_pkg::MzRefW-1:0]                      mzref_i,
  input  logic [tva_cfg_pkg::TotalW-1:0]                      tt_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] tprev_i,
  // response
  output logic                                                resp_valid_o,
  output logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] tc_o,
  output logic [tva_cfg_pkg::StatusW-1:0]                     status_o,
  output logic                                                status_valid_o,
  output logic                                                busy_o,
  // trace
  output logic                                                iter_valid_o,
  output logic [$clog2(tva_cfg_pkg::Particles)-1:0]           iter_gbest_o,
  output logic [tva_cfg_pkg::CostW-1:0]                       iter_cost_o
);
  localparam int W = tva_cfg_pkg::Wheels;

  // ---- solve state: busy from the request edge to the response
  logic busy_q, busy_d;
  logic setup_done, swarm_done, swarm_busy;
  logic take;
  // Ready while idle and in the cycle of the response, so that solves can run back to back.
  assign req_ready_o = !busy_q || swarm_done;
  assign take = req_valid_i && req_ready_o;
  always_comb begin
    busy_d = busy_q;
    if (swarm_done) busy_d = 1'b0;
    if (take) busy_d = 1'b1;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) busy_q <= 1'b0;
    else         busy_q <= busy_d;
  end
  assign busy_o = busy_q;

  // ---- set-up: model registers, held until the next request
  logic [W*tva_cfg_pkg::PhiW-1:0]    phi_unused;
  logic [W*tva_cfg_pkg::GammaW-1:0]  gamma;
  logic [W*tva_cfg_pkg::GainW-1:0]   gain_unused;
  logic [W*tva_cfg_pkg::KlimW-1:0]   klim;
  logic [W*tva_cfg_pkg::KappaW-1:0]  x0_unused;
  // response form of the prediction (hls/alloc/config.hpp): G_1..G_2, M_0..M_2, X_1..X_3, MzX
  logic [(tva_cfg_pkg::Horizon-1)*W*tva_cfg_pkg::GmW-1:0] gm;
  logic [tva_cfg_pkg::Horizon*W*tva_cfg_pkg::MCoefW-1:0]  mc;
  logic [tva_cfg_pkg::Horizon*W*tva_cfg_pkg::XAccW-1:0]   xs;
  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::MzAccW-1:0]    mzx;
  logic [W*tva_cfg_pkg::CkW-1:0]     ck_unused;
  logic [W*tva_cfg_pkg::TorqueW-1:0] tprev_c;
  logic [tva_cfg_pkg::TotalW-1:0]    ttc;
  logic [tva_cfg_pkg::MzW-1:0]       mzr;
  logic [tva_cfg_pkg::InvSpeedW-1:0] inv_v_unused;
  logic [W*tva_cfg_pkg::TorqueW-1:0] sca;

  tva_setup u_setup (
    .clk_i, .rst_ni,
    .start_i  (take),
    .kappa_i, .fz_i, .mu_i, .v_i, .mzref_i, .tt_i, .tprev_i,
    .done_o   (setup_done),
    .phi_o    (phi_unused),
    .gamma_o  (gamma),
    .gain_o   (gain_unused),
    .klim_o   (klim),
    .x0_o     (x0_unused),
    .ck_o     (ck_unused),
    .tprev_o  (tprev_c),
    .ttc_o    (ttc),
    .mzr_o    (mzr),
    .inv_v_o  (inv_v_unused),
    .status_o (status_o),
    .sca_o    (sca),
    .gm_o     (gm),
    .mc_o     (mc),
    .xs_o     (xs),
    .mzx_o    (mzx)
  );

  // ---- random lanes
  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::EvalWordW-1:0] words;
  logic rand_next;
  tva_rng_bank u_rng (
    .clk_i, .rst_ni,
    .reseed_i (clear_i),
    .next_i   (rand_next),
    .words_o  (words)
  );

  // ---- swarm: starts at the edge after the set-up's last
  tva_swarm u_swarm (
    .clk_i, .rst_ni,
    .clear_i,
    .start_i      (setup_done),
    .gamma_i      (gamma),
    .gm_i         (gm),
    .mc_i         (mc),
    .xs_i         (xs),
    .mzx_i        (mzx),
    .klim_i       (klim),
    .tprev_i      (tprev_c),
    .ttc_i        (ttc),
    .mzr_i        (mzr),
    .sca_i        (sca),
    .rand_words_i (words),
    .rand_next_o  (rand_next),
    .busy_o       (swarm_busy),
    .done_o       (swarm_done),
    .tc_o,
    .iter_valid_o, .iter_gbest_o, .iter_cost_o
  );
  assign resp_valid_o = swarm_done;
  assign status_valid_o = setup_done;

  // Set-up outputs the swarm does not read (intermediate model values, kept as outputs for the
  // set-up's own bench): named sinks.
  logic unused_ok;
  assign unused_ok = ^{ck_unused, inv_v_unused, phi_unused, gain_unused, x0_unused, swarm_busy};
endmodule

`default_nettype wire
