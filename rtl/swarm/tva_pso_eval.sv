// tva_pso_eval.sv - the pipelined particle evaluator of the PSO-MPC allocator: one particle per
// clock (II = 1) through move or initial position, repair and cost, bit for bit equal to
// move_particle / init_position, repair_position and cost of hls/alloc/pso_mpc.hpp.
//
// Timing: a particle driven at in_* before edge k (sampled at edge k) is at out_* after edge
// k + EvalLatency - 2, i.e. EvalLatency - 1 register stages (unit latency EvalLatency - 1 in the
// rtl/README.md convention). The swarm control adds the last stage of the cycle model (the
// compare with the personal best), so a particle takes EvalLatency cycles in all.
//   stages 1-2   tva_eval_move x Dims: c r, w v, differences | v' and x' (or the initial x, v = 0)
//   stage 3      tva_eval_c2t x Horizon: coordinates -> torques, box clamp
//   stages 4..   tva_eval_repair_pass x Horizon, one stage per pass (RepairPasses)
//   next 5       tva_eval_cost (products, x and Mz sums, dead zone, squares, weights and tree);
//                beside it tva_eval_t2c writes the repaired position back (x_o), delayed to line
//                up with cost_o
// Modes (in_mode_i): tva_cfg_pkg::EvalModeMove (x_i, v_i, xb_i = personal best, xg_i = global
// best, words_i lane d at [EvalWordW d +: EvalWordW]), EvalModeInitRandom (x = lo + R (word >> 16),
// v = 0; only the words are read), EvalModeInitGiven (x = x_i as given, e.g. a warm start, v = 0).
// The model inputs (gamma_i .. mzr_i, FxModelT of hls/alloc/pso_mpc.hpp; flat, wheel fastest:
// gm_i element (k, i) = G_{k+1} at [(k*Wheels + i)*GmW], mc_i (m, i) = M_m at
// [(m*Wheels + i)*MCoefW], xs_i (j, i) = X_{j+1} at [(j*Wheels + i)*XAccW], mzx_i j = MzX_{j+1} at
// [j*MzAccW]) must be stable while particles are in flight (one solve).
// Reset: only the valid bits; datapath registers hold don't-care values while out_valid_o = 0.
`default_nettype none

module tva_pso_eval (
  input  logic                                                clk_i,
  input  logic                                                rst_ni,
  // per-solve model (from the set-up), stable for the whole solve
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::GammaW-1:0]  gamma_i,
  input  logic [(tva_cfg_pkg::Horizon-1)*tva_cfg_pkg::Wheels*tva_cfg_pkg::GmW-1:0] gm_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::MCoefW-1:0]  mc_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::XAccW-1:0]   xs_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::MzAccW-1:0] mzx_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::KlimW-1:0]   klim_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] tprev_i,
  input  logic [tva_cfg_pkg::TotalW-1:0]                      ttc_i,
  input  logic [tva_cfg_pkg::MzW-1:0]                         mzr_i,
  // one particle in per clock
  input  logic                                                in_valid_i,
  input  logic [1:0]                                          in_mode_i,
  input  logic [$clog2(tva_cfg_pkg::Particles)-1:0]           in_idx_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      x_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xb_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xg_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::VelW-1:0]      v_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::EvalWordW-1:0] words_i,
  // the same particle, EvalLatency - 1 edges later
  output logic                                                out_valid_o,
  output logic [$clog2(tva_cfg_pkg::Particles)-1:0]           out_idx_o,
  output logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      x_o,
  output logic [tva_cfg_pkg::Dims*tva_cfg_pkg::VelW-1:0]      v_o,
  output logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] u_o,
  output logic [tva_cfg_pkg::CostW-1:0]                       cost_o
);
  localparam int Dims = tva_cfg_pkg::Dims;
  localparam int H = tva_cfg_pkg::Horizon;
  localparam int Wheels = tva_cfg_pkg::Wheels;
  localparam int PosW = tva_cfg_pkg::PosW;
  localparam int VelW = tva_cfg_pkg::VelW;
  localparam int TorqueW = tva_cfg_pkg::TorqueW;
  localparam int WordW = tva_cfg_pkg::EvalWordW;
  localparam int Passes = tva_cfg_pkg::RepairPasses;
  localparam int IdxW = $clog2(tva_cfg_pkg::Particles);
  localparam int UW = Wheels * TorqueW;  // one step of the plan
  localparam int PlanW = H * UW;

  // Register stages of the parts (their structure) and the total the cycle model asks for.
  localparam int MoveStages = 2;      // tva_eval_move
  localparam int C2tStages = 1;       // the register after tva_eval_c2t
  localparam int CostStages = 5;      // tva_eval_cost
  localparam int Stages = MoveStages + C2tStages + Passes + CostStages;
  if (Stages != tva_cfg_pkg::EvalLatency - 1) begin : g_bad_latency
    $error("tva_pso_eval: the stages must add up to EvalLatency - 1");
  end
  if (Dims != 3 * H) begin : g_bad_dims
    $error("tva_pso_eval: three Hadamard coordinates per step");
  end

  // ---------------------------------------------------------------- valid and tag
  logic [Stages-1:0] valid_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else begin
      valid_q <= {valid_q[Stages-2:0], in_valid_i};
    end
  end
  assign out_valid_o = valid_q[Stages-1];
  tva_delay #(.W(IdxW), .N(Stages)) u_dly_idx (.clk_i, .d_i(in_idx_i), .q_o(out_idx_o));

  // ---------------------------------------------------------------- stages 1-2: move
  logic [Dims*PosW-1:0] xm;
  logic [Dims*VelW-1:0] vm;
  for (genvar d = 0; d < Dims; d++) begin : g_move
    tva_eval_move u_move (
      .clk_i,
      .mode_i (in_mode_i),
      .word_i (words_i[d*WordW +: WordW]),
      .x_i    (x_i[d*PosW +: PosW]),
      .xb_i   (xb_i[d*PosW +: PosW]),
      .xg_i   (xg_i[d*PosW +: PosW]),
      .v_i    (v_i[d*VelW +: VelW]),
      .x_o    (xm[d*PosW +: PosW]),
      .v_o    (vm[d*VelW +: VelW])
    );
  end
  tva_delay #(.W(Dims*VelW), .N(Stages - MoveStages)) u_dly_v (.clk_i, .d_i(vm), .q_o(v_o));

  // ---------------------------------------------------------------- stage 3: coords -> torques
  // plan_q[p*PlanW +: PlanW]: the plan after the box clamp (p = 0) and after repair pass p
  logic [(Passes+1)*PlanW-1:0] plan_q;
  logic [PlanW-1:0] plan_c2t;
  for (genvar j = 0; j < H; j++) begin : g_c2t
    tva_eval_c2t u_c2t (
      .ttc_i (ttc_i),
      .a_i   (xm[(3*j + 0)*PosW +: PosW]),
      .b_i   (xm[(3*j + 1)*PosW +: PosW]),
      .c_i   (xm[(3*j + 2)*PosW +: PosW]),
      .t_o   (plan_c2t[j*UW +: UW])
    );
  end
  always_ff @(posedge clk_i) plan_q[0 +: PlanW] <= plan_c2t;

  // ---------------------------------------------------------------- repair passes
  for (genvar p = 1; p <= Passes; p++) begin : g_pass
    logic [PlanW-1:0] plan_d;
    for (genvar j = 0; j < H; j++) begin : g_step
      tva_eval_repair_pass u_pass (
        .ttc_i (ttc_i),
        .t_i   (plan_q[(p-1)*PlanW + j*UW +: UW]),
        .t_o   (plan_d[j*UW +: UW])
      );
    end
    always_ff @(posedge clk_i) plan_q[p*PlanW +: PlanW] <= plan_d;
  end
  logic [PlanW-1:0] plan_rep;
  assign plan_rep = plan_q[Passes*PlanW +: PlanW];

  // ---------------------------------------------------------------- cost, write-back, plan out
  tva_eval_cost u_cost (
    .clk_i,
    .gamma_i, .gm_i, .mc_i, .xs_i, .mzx_i, .klim_i, .tprev_i, .mzr_i,
    .u_i    (plan_rep),
    .cost_o (cost_o)
  );
  logic [Dims*PosW-1:0] xw;
  for (genvar j = 0; j < H; j++) begin : g_t2c
    tva_eval_t2c u_t2c (
      .t_i (plan_rep[j*UW +: UW]),
      .a_o (xw[(3*j + 0)*PosW +: PosW]),
      .b_o (xw[(3*j + 1)*PosW +: PosW]),
      .c_o (xw[(3*j + 2)*PosW +: PosW])
    );
  end
  tva_delay #(.W(Dims*PosW), .N(CostStages)) u_dly_x (.clk_i, .d_i(xw), .q_o(x_o));
  tva_delay #(.W(PlanW), .N(CostStages)) u_dly_u (.clk_i, .d_i(plan_rep), .q_o(u_o));
endmodule

`default_nettype wire
