// tva_pso_eval.sv - the pipelined particle evaluator of the PSO-MPC allocator: one horizon step
// of a particle per clock (a particle every EvalInterval = Horizon clocks) through move or
// initial position, repair and cost, bit for bit equal to move_particle / init_position,
// repair_position and cost of hls/alloc/pso_mpc.hpp.
//
// Use: drive a particle for EvalInterval consecutive clocks with in_valid_i = 1 and in_slice_i
// = 0, 1, .., Horizon-1 (step j: coordinates a_j b_j c_j, the lanes' words of those coordinates,
// the torques u(k+j)); the particle's inputs (x_i .. words_i, in_mode_i, in_idx_i) are held over
// its clocks. Particles follow back to back or with idle clocks between them.
// Timing: step j driven before edge k (sampled at edge k) is at the stage outputs after edge
// k + EvalLatency - 2, i.e. EvalLatency - 1 register stages (unit latency EvalLatency - 1 in the
// rtl/README.md convention); out_valid_o and the whole particle (x_o, v_o, u_o, cost_o) show
// with the last step. next_valid_o / next_idx_o announce it one clock before (the swarm reads
// the personal-best cost then). The swarm control adds the last stage of the cycle model (the
// compare with the personal best), so a particle takes EvalInterval - 1 + EvalLatency cycles.
//   stages 1-2   tva_eval_move x 3: c r, w v, differences | v' and x' (or the initial x, v = 0)
//   stage 3      tva_eval_c2t: coordinates -> torques of the step, box clamp
//   stages 4..   tva_eval_repair_pass, one stage per pass (RepairPasses)
//   next 5       tva_eval_cost (the step's products, x and Mz, dead zone, squares, running sums;
//                weights and tree with the last step); beside it tva_eval_t2c writes the
//                repaired step back (coordinates), delayed to line up with cost_o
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
  // one step of a particle in per clock
  input  logic                                                in_valid_i,
  input  logic [tva_cfg_pkg::EvalSliceW-1:0]                  in_slice_i,  // horizon step j
  input  logic [1:0]                                          in_mode_i,
  input  logic [$clog2(tva_cfg_pkg::Particles)-1:0]           in_idx_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      x_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xb_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xg_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::VelW-1:0]      v_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::EvalWordW-1:0] words_i,
  // the particle, EvalLatency - 1 edges after its last step
  output logic                                                next_valid_o,  // out_valid_o at the next edge
  output logic [$clog2(tva_cfg_pkg::Particles)-1:0]           next_idx_o,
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

  // Register stages of the parts (their structure) and the total the cycle model asks for.
  localparam int MoveStages = 2;      // tva_eval_move
  localparam int C2tStages = 1;       // the register after tva_eval_c2t
  localparam int CostStages = 5;      // tva_eval_cost
  localparam int Stages = MoveStages + C2tStages + Passes + CostStages;
  if (Stages != tva_cfg_pkg::EvalLatency - 1) begin : g_bad_latency
    $error("tva_pso_eval: the stages must add up to EvalLatency - 1");
  end
  if (Dims != 3 * H || tva_cfg_pkg::EvalInterval != H || H > 3) begin : g_bad_dims
    $error("tva_pso_eval: three Hadamard coordinates per step, one step per clock (EvalInterval = Horizon <= 3)");
  end

  // ---------------------------------------------------------------- valid and tags
  // valid_q[s], slice_q[s]: the step registered at stage s + 1
  localparam int SliceW = tva_cfg_pkg::EvalSliceW;
  logic [Stages-1:0] valid_q;
  logic [Stages*SliceW-1:0] slice_q;
  logic [Stages*IdxW-1:0] idx_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else begin
      valid_q <= {valid_q[Stages-2:0], in_valid_i};
    end
  end
  always_ff @(posedge clk_i) begin
    slice_q <= {slice_q[(Stages-1)*SliceW-1:0], in_slice_i};
    idx_q <= {idx_q[(Stages-1)*IdxW-1:0], in_idx_i};
  end
  localparam logic [SliceW-1:0] LastSlice = SliceW'(H - 1);
  logic [SliceW-1:0] out_slice;
  assign out_slice = slice_q[(Stages-1)*SliceW +: SliceW];
  assign out_valid_o = valid_q[Stages-1] && out_slice == LastSlice;
  assign out_idx_o = idx_q[(Stages-1)*IdxW +: IdxW];
  assign next_valid_o = valid_q[Stages-2] && slice_q[(Stages-2)*SliceW +: SliceW] == LastSlice;
  assign next_idx_o = idx_q[(Stages-2)*IdxW +: IdxW];

  // ---------------------------------------------------------------- the step's inputs
  localparam int SW = 3;  // coordinates per step
  logic [SW*PosW-1:0] sx, sxb, sxg;
  logic [SW*VelW-1:0] sv;
  logic [SW*WordW-1:0] sw;
  always_comb begin
    sx = x_i[0 +: SW*PosW];
    sxb = xb_i[0 +: SW*PosW];
    sxg = xg_i[0 +: SW*PosW];
    sv = v_i[0 +: SW*VelW];
    sw = words_i[0 +: SW*WordW];
    for (int j = 1; j < H; j++) begin
      if (in_slice_i == SliceW'(j)) begin
        sx = x_i[j*SW*PosW +: SW*PosW];
        sxb = xb_i[j*SW*PosW +: SW*PosW];
        sxg = xg_i[j*SW*PosW +: SW*PosW];
        sv = v_i[j*SW*VelW +: SW*VelW];
        sw = words_i[j*SW*WordW +: SW*WordW];
      end
    end
  end

  // ---------------------------------------------------------------- stages 1-2: move
  logic [SW*PosW-1:0] xm;
  logic [SW*VelW-1:0] vm;
  for (genvar d = 0; d < SW; d++) begin : g_move
    tva_eval_move u_move (
      .clk_i,
      .mode_i (in_mode_i),
      .word_i (sw[d*WordW +: WordW]),
      .x_i    (sx[d*PosW +: PosW]),
      .xb_i   (sxb[d*PosW +: PosW]),
      .xg_i   (sxg[d*PosW +: PosW]),
      .v_i    (sv[d*VelW +: VelW]),
      .x_o    (xm[d*PosW +: PosW]),
      .v_o    (vm[d*VelW +: VelW])
    );
  end
  logic [SW*VelW-1:0] vs_out;
  tva_delay #(.W(SW*VelW), .N(Stages - MoveStages)) u_dly_v (.clk_i, .d_i(vm), .q_o(vs_out));

  // ---------------------------------------------------------------- stage 3: coords -> torques
  // step_q[p*UW +: UW]: the step after the box clamp (p = 0) and after repair pass p
  logic [(Passes+1)*UW-1:0] step_q;
  logic [UW-1:0] step_c2t;
  tva_eval_c2t u_c2t (
    .ttc_i (ttc_i),
    .a_i   (xm[0*PosW +: PosW]),
    .b_i   (xm[1*PosW +: PosW]),
    .c_i   (xm[2*PosW +: PosW]),
    .t_o   (step_c2t)
  );
  always_ff @(posedge clk_i) step_q[0 +: UW] <= step_c2t;

  // ---------------------------------------------------------------- repair passes
  for (genvar p = 1; p <= Passes; p++) begin : g_pass
    logic [UW-1:0] step_d;
    tva_eval_repair_pass u_pass (
      .ttc_i (ttc_i),
      .t_i   (step_q[(p-1)*UW +: UW]),
      .t_o   (step_d)
    );
    always_ff @(posedge clk_i) step_q[p*UW +: UW] <= step_d;
  end
  logic [UW-1:0] step_rep;
  assign step_rep = step_q[Passes*UW +: UW];

  // ---------------------------------------------------------------- cost, write-back, particle out
  tva_eval_cost u_cost (
    .clk_i,
    .gamma_i, .gm_i, .mc_i, .xs_i, .mzx_i, .klim_i, .tprev_i, .mzr_i,
    .u_i     (step_rep),
    .slice_i (slice_q[(MoveStages + C2tStages + Passes - 1)*SliceW +: SliceW]),
    .cost_o  (cost_o)
  );
  logic [SW*PosW-1:0] xw, xs_out;
  logic [UW-1:0] us_out;
  tva_eval_t2c u_t2c (
    .t_i (step_rep),
    .a_o (xw[0*PosW +: PosW]),
    .b_o (xw[1*PosW +: PosW]),
    .c_o (xw[2*PosW +: PosW])
  );
  tva_delay #(.W(SW*PosW), .N(CostStages)) u_dly_x (.clk_i, .d_i(xw), .q_o(xs_out));
  tva_delay #(.W(UW), .N(CostStages)) u_dly_u (.clk_i, .d_i(step_rep), .q_o(us_out));

  // Steps 0 .. H-2 of the particle at the outputs are held until its last step comes out.
  for (genvar j = 0; j < H; j++) begin : g_out
    if (j < H - 1) begin : g_held
      logic [SW*PosW-1:0] hx_q;
      logic [SW*VelW-1:0] hv_q;
      logic [UW-1:0] hu_q;
      always_ff @(posedge clk_i) begin
        if (valid_q[Stages-1] && out_slice == SliceW'(j)) begin
          hx_q <= xs_out;
          hv_q <= vs_out;
          hu_q <= us_out;
        end
      end
      assign x_o[j*SW*PosW +: SW*PosW] = hx_q;
      assign v_o[j*SW*VelW +: SW*VelW] = hv_q;
      assign u_o[j*UW +: UW] = hu_q;
    end else begin : g_last
      assign x_o[j*SW*PosW +: SW*PosW] = xs_out;
      assign v_o[j*SW*VelW +: SW*VelW] = vs_out;
      assign u_o[j*UW +: UW] = us_out;
    end
  end

`ifndef SYNTHESIS
  // The steps of a particle come on consecutive clocks, in order (tva_eval_cost reads the
  // previous clock's step).
  logic [SliceW-1:0] in_slice_q;
  logic in_valid_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_valid_q <= 1'b0;
      in_slice_q <= '0;
    end else begin
      in_valid_q <= in_valid_i;
      in_slice_q <= in_slice_i;
      if (in_valid_i && in_slice_i != '0) begin
        assert (in_valid_q && in_slice_i == in_slice_q + SliceW'(1))
          else $error("tva_pso_eval: step %0d does not follow step %0d of the same particle", in_slice_i, in_slice_i - 1);
      end
      if (in_valid_q && in_slice_q != LastSlice) begin
        assert (in_valid_i) else $error("tva_pso_eval: a particle left after step %0d", in_slice_q);
      end
    end
  end
`endif
endmodule

`default_nettype wire
