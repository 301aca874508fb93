// tva_pso_eval.sv - the pipelined particle evaluator of the PSO-MPC allocator: half a horizon
// step of a particle per clock (a particle every EvalInterval = 2 Horizon clocks) through move,
// initial or pattern-search position, repair and cost, bit for bit equal to move_particle /
// init_position / offset_position, repair_position and cost of hls/alloc/pso_mpc.hpp.
//
// Use: drive a particle for EvalInterval consecutive clocks with in_valid_i = 1 and in_slice_i
// = 0, 1, .., EvalInterval-1 (slice s = 2 j + h: half h of step j; step j has coordinates a_j b_j
// c_j, the lanes' words of those coordinates, the torques u(k+j)); the particle's inputs (x_i ..
// words_i, in_mode_i, in_idx_i) are held over its clocks. Particles follow back to back or with
// idle clocks between them.
// Timing: slice s driven before edge k (sampled at edge k) is at the stage outputs after edge
// k + EvalLatency - 2, i.e. EvalLatency - 1 register stages (unit latency EvalLatency - 1 in the
// rtl/README.md convention); out_valid_o and the whole particle (x_o, v_o, u_o, cost_o) show
// with the last slice. next_valid_o / next_idx_o announce it one clock before (the swarm reads
// the personal-best cost then). The swarm control adds the last stage of the cycle model (the
// compare with the personal best), so a particle takes EvalInterval - 1 + EvalLatency cycles.
// Slot table (stage n of a slice: registered n edges after the edge that sampled it; a step is
// counted from its second slice h = 1, whose first slice came one clock before):
//   stages 1-2   tva_eval_move x 2: h = 0 moves a_j (unit 0) and b_j (unit 1), h = 1 moves c_j
//                (unit 0; unit 1's result unused); a_j b_j (and their v) held one clock
//   stage 3      tva_eval_c2t once per step (h = 1): a_j b_j c_j -> torques, box clamp
//   stages 4-6   repair: unit A takes pass 1 (stage 4) and, on the next clock, pass 2 (stage
//                5) of the same step; unit B pass 3 (stage 6). Steps come two clocks apart, so
//                unit A is never asked for two steps at once.
//   stage 7      the repaired step held one clock: the cost takes its wheel pair FL FR from
//                stage 6 (slice 2 j) and RL RR from this register (slice 2 j + 1)
//   stages 8-13  tva_eval_cost (six stages, its slot table); beside it tva_eval_t2c writes the
//                repaired step back (coordinates), delayed to line up with cost_o
// Modes (in_mode_i): tva_cfg_pkg::EvalModeMove (x_i, v_i, xb_i = personal best, xg_i = global
// best, words_i lane d at [EvalWordW d +: EvalWordW]), EvalModeInitRandom (x = lo + R (word >> 16),
// v = 0; only the words are read), EvalModeInitGiven (x = x_i as given, e.g. a warm start, v = 0),
// EvalModePattern (x = xg_i + v_i clamped to the box, v_i = the pattern candidate's offsets).
// The model inputs (gamma_i .. mzr_i, FxModelT of hls/alloc/pso_mpc.hpp; flat, wheel fastest:
// gm_i element (k, i) = G_{k+1} at [(k*Wheels + i)*GmW], mc_i (m, i) = M_m at
// [(m*Wheels + i)*MCoefW], xs_i (j, i) = X_{j+1} at [(j*Wheels + i)*XAccW], mzx_i j = MzX_{j+1} at
// [j*MzAccW]) must be stable while particles are in flight (one solve).
// Written for H = 3 steps of three coordinates, EvalInterval = 2 H, three repair passes and
// four wheels (checked at elaboration).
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
  // half a step of a particle in per clock
  input  logic                                                in_valid_i,
  input  logic [tva_cfg_pkg::EvalSliceW-1:0]                  in_slice_i,  // slice s = 2 j + h: half h of step j
  input  logic [1:0]                                          in_mode_i,
  input  logic [$clog2(tva_cfg_pkg::Particles)-1:0]           in_idx_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      x_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xb_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xg_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::VelW-1:0]      v_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::EvalWordW-1:0] words_i,
  // the particle, EvalLatency - 1 edges after its last slice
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
  localparam int T = tva_cfg_pkg::EvalInterval;
  localparam int Wheels = tva_cfg_pkg::Wheels;
  localparam int PosW = tva_cfg_pkg::PosW;
  localparam int VelW = tva_cfg_pkg::VelW;
  localparam int TorqueW = tva_cfg_pkg::TorqueW;
  localparam int WordW = tva_cfg_pkg::EvalWordW;
  localparam int Passes = tva_cfg_pkg::RepairPasses;
  localparam int IdxW = $clog2(tva_cfg_pkg::Particles);
  localparam int UW = Wheels * TorqueW;  // one step of the plan
  localparam int PairW = 2 * TorqueW;    // one wheel pair

  // Register stages of the parts (their structure) and the total the cycle model asks for.
  localparam int MoveStages = 2;      // tva_eval_move
  localparam int C2tStages = 1;       // the register after tva_eval_c2t
  localparam int RepStages = 3;       // repair units A (two passes) and B
  localparam int PairStages = 1;      // the repaired step held for its second wheel pair
  localparam int CostStages = 6;      // tva_eval_cost
  localparam int Stages = MoveStages + C2tStages + RepStages + PairStages + CostStages;
  if (Stages != tva_cfg_pkg::EvalLatency - 1) begin : g_bad_latency
    $error("tva_pso_eval: the stages must add up to EvalLatency - 1");
  end
  if (Dims != 3 * H || T != 2 * H || H != 3 || Passes != 3 || Wheels != 4) begin : g_bad_dims
    $error("tva_pso_eval: written for three Hadamard coordinates per step, two clocks per step (EvalInterval = 2 Horizon), Horizon 3, three repair passes, four wheels");
  end

  // ---------------------------------------------------------------- valid and tags
  // valid_q[s], slice_q[s]: the slice registered at stage s + 1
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
  localparam logic [SliceW-1:0] LastSlice = SliceW'(T - 1);
  logic [SliceW-1:0] out_slice;
  assign out_slice = slice_q[(Stages-1)*SliceW +: SliceW];
  assign out_valid_o = valid_q[Stages-1] && out_slice == LastSlice;
  assign out_idx_o = idx_q[(Stages-1)*IdxW +: IdxW];
  assign next_valid_o = valid_q[Stages-2] && slice_q[(Stages-2)*SliceW +: SliceW] == LastSlice;
  assign next_idx_o = idx_q[(Stages-2)*IdxW +: IdxW];

  // ---------------------------------------------------------------- the slice's inputs
  // unit 0: coordinate 3 j (h = 0) or 3 j + 2 (h = 1); unit 1: coordinate 3 j + 1 (h = 0); as
  // AND-OR multiplexers over the one-hot step j (s = 2 j + h)
  localparam int SW = 3;  // coordinates per step
  localparam int CW = 3 * PosW + VelW + WordW;  // x, xb, xg, v, word of a coordinate
  logic [H-1:0] step_sel;
  logic in_h;
  always_comb begin
    for (int j = 0; j < H; j++) begin
      step_sel[j] = in_slice_i == SliceW'(2 * j) || in_slice_i == SliceW'(2 * j + 1);
    end
  end
  assign in_h = in_slice_i[0];
  logic [Dims*CW-1:0] coord_in;  // coordinate d at [d*CW +: CW]
  for (genvar d = 0; d < Dims; d++) begin : g_coord
    assign coord_in[d*CW +: CW] = {words_i[d*WordW +: WordW], v_i[d*VelW +: VelW],
                                   xg_i[d*PosW +: PosW], xb_i[d*PosW +: PosW], x_i[d*PosW +: PosW]};
  end
  logic [CW-1:0] c0_a, c0_c, c1_b, c0, c1;
  always_comb begin
    c0_a = '0;
    c0_c = '0;
    c1_b = '0;
    for (int j = 0; j < H; j++) begin
      c0_a = c0_a | ({CW{step_sel[j]}} & coord_in[(SW*j + 0)*CW +: CW]);
      c1_b = c1_b | ({CW{step_sel[j]}} & coord_in[(SW*j + 1)*CW +: CW]);
      c0_c = c0_c | ({CW{step_sel[j]}} & coord_in[(SW*j + 2)*CW +: CW]);
    end
  end
  assign c0 = in_h ? c0_c : c0_a;
  assign c1 = c1_b;
  logic [2*PosW-1:0] sx, sxb, sxg;
  logic [2*VelW-1:0] sv;
  logic [2*WordW-1:0] sw;
  assign {sw[0 +: WordW], sv[0 +: VelW], sxg[0 +: PosW], sxb[0 +: PosW], sx[0 +: PosW]} = c0;
  assign {sw[WordW +: WordW], sv[VelW +: VelW], sxg[PosW +: PosW], sxb[PosW +: PosW], sx[PosW +: PosW]} = c1;

  // ---------------------------------------------------------------- stages 1-2: move
  logic [2*PosW-1:0] xm;
  logic [2*VelW-1:0] vm;
  for (genvar u = 0; u < 2; u++) begin : g_move
    tva_eval_move u_move (
      .clk_i,
      .mode_i (in_mode_i),
      .word_i (sw[u*WordW +: WordW]),
      .x_i    (sx[u*PosW +: PosW]),
      .xb_i   (sxb[u*PosW +: PosW]),
      .xg_i   (sxg[u*PosW +: PosW]),
      .v_i    (sv[u*VelW +: VelW]),
      .x_o    (xm[u*PosW +: PosW]),
      .v_o    (vm[u*VelW +: VelW])
    );
  end
  // a_j b_j and their velocities (h = 0) held for c_j (h = 1, one clock later)
  logic [2*PosW-1:0] xab_q;
  logic [2*VelW-1:0] vab_q;
  always_ff @(posedge clk_i) begin
    xab_q <= xm;
    vab_q <= vm;
  end
  logic [SW*VelW-1:0] vstep, vs_out;
  assign vstep = {vm[0 +: VelW], vab_q};
  tva_delay #(.W(SW*VelW), .N(Stages - MoveStages)) u_dly_v (.clk_i, .d_i(vstep), .q_o(vs_out));

  // ---------------------------------------------------------------- stage 3: coords -> torques
  logic [UW-1:0] step_c2t, c2t_q;
  tva_eval_c2t u_c2t (
    .ttc_i (ttc_i),
    .a_i   (xab_q[0*PosW +: PosW]),
    .b_i   (xab_q[1*PosW +: PosW]),
    .c_i   (xm[0*PosW +: PosW]),
    .t_o   (step_c2t)
  );
  always_ff @(posedge clk_i) c2t_q <= step_c2t;

  // ---------------------------------------------------------------- stages 4-6: repair
  // unit A: pass 1 of a step whose torques are at stage 3 (h = 1 there), else pass 2 of the
  // step it took on the previous clock; unit B: pass 3
  logic fresh3;
  assign fresh3 = valid_q[MoveStages + C2tStages - 1] && slice_q[(MoveStages + C2tStages - 1)*SliceW];
  logic [UW-1:0] ra_in, ra_d, ra_q, rb_d, rb_q;
  assign ra_in = fresh3 ? c2t_q : ra_q;
  // unit A's input multiplexer is one logic level in front of a pass: its r (1/n) takes a
  // second multiplier for r's top bits (MulSmallW = 0) instead of shifted adds, so that its
  // path stays shorter than unit B's
  tva_eval_repair_pass #(.MulSmallW(0)) u_pass_a (.ttc_i(ttc_i), .t_i(ra_in), .t_o(ra_d));
  tva_eval_repair_pass u_pass_b (.ttc_i(ttc_i), .t_i(ra_q), .t_o(rb_d));
  always_ff @(posedge clk_i) begin
    ra_q <= ra_d;
    rb_q <= rb_d;
  end
  logic [UW-1:0] step_rep;
  assign step_rep = rb_q;

  // ---------------------------------------------------------------- stage 7: wheel pairs
  // slice 2 j: FL FR of step j from stage 6; slice 2 j + 1: RL RR from the held copy. Clocks
  // without a particle carry slice 0 into the cost (its slot table).
  localparam int PairTag = MoveStages + C2tStages + RepStages;  // the tag of stage 7
  logic [PairW-1:0] rep_hold_q;  // RL RR of the step at stage 6
  always_ff @(posedge clk_i) rep_hold_q <= step_rep[PairW +: PairW];
  logic pair_h;
  logic [SliceW-1:0] cost_slice;
  logic [PairW-1:0] cost_pair;
  assign pair_h = slice_q[PairTag*SliceW];
  assign cost_slice = valid_q[PairTag] ? slice_q[PairTag*SliceW +: SliceW] : '0;
  assign cost_pair = pair_h ? rep_hold_q : step_rep[0 +: PairW];

  // ---------------------------------------------------------------- cost, write-back, particle out
  tva_eval_cost u_cost (
    .clk_i,
    .gamma_i, .gm_i, .mc_i, .xs_i, .mzx_i, .klim_i, .tprev_i, .mzr_i,
    .u_i     (cost_pair),
    .slice_i (cost_slice),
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
  tva_delay #(.W(SW*PosW), .N(PairStages + CostStages)) u_dly_x (.clk_i, .d_i(xw), .q_o(xs_out));
  tva_delay #(.W(UW), .N(PairStages + CostStages)) u_dly_u (.clk_i, .d_i(step_rep), .q_o(us_out));

  // Steps 0 .. H-2 of the particle at the outputs (with their second slice) are held until its
  // last slice comes out.
  for (genvar j = 0; j < H; j++) begin : g_out
    if (j < H - 1) begin : g_held
      logic [SW*PosW-1:0] hx_q;
      logic [SW*VelW-1:0] hv_q;
      logic [UW-1:0] hu_q;
      always_ff @(posedge clk_i) begin
        if (valid_q[Stages-1] && out_slice == SliceW'(2 * j + 1)) begin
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
  // The slices of a particle come on consecutive clocks, in order (the move pairs a step's two
  // slices, repair unit A and tva_eval_cost read the previous clocks).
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
          else $error("tva_pso_eval: slice %0d does not follow slice %0d of the same particle", in_slice_i, in_slice_i - 1);
      end
      if (in_valid_q && in_slice_q != LastSlice) begin
        assert (in_valid_i) else $error("tva_pso_eval: a particle left after slice %0d", in_slice_q);
      end
    end
  end
`endif
endmodule

`default_nettype wire
