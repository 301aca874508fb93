// tva_swarm.sv - the PSO of one solve: control, particle memories, personal and global bests,
// around the pipelined evaluator tva_pso_eval. Equals PsoMpcT::swarm() of hls/alloc/pso_mpc.hpp
// bit for bit and the SWARM schedule of hls/alloc/cycle_model.hpp cycle for cycle.
//
// Use: hold the model inputs (and sca_i) stable, pulse start_i for one cycle while busy_o is 0;
// with the edge that samples start_i as edge 1, done_o is 1 (one cycle) after edge
// SwarmCycles + FinalCycles; tc_o holds u(k) of the best plan from then until the next done_o.
// rand_words_i are the current words of the Dims random lanes; rand_next_o = 1 tells the lanes
// to advance at the coming edge (one draw of every lane). clear_i forgets the previous plan (warm
// start of particle 0). iter_valid_o pulses once per iteration 0..Iterations when that
// iteration's global best (iter_gbest_o, iter_cost_o) is final (after its last particle's
// compare).
//
// Schedule (hls/alloc/cycle_model.hpp SWARM; T = EvalInterval, the evaluator's clocks per
// particle, half a horizon step each; L = EvalLatency; P = Particles). Evaluation e = it P + p
// (it = 0 .. Iterations) takes feed slots T e .. T e + T - 1 (slot 0 is edge 2), one slice per
// slot, with no gap between particles or iterations (it = 0: random or warm-start position;
// 0 < it <= MoveIterations: MOVE from x, v, xb of particle p and the gbest position; later
// iterations: PATTERN, the gbest position plus the offsets of the pattern candidate, see
// below); the lanes advance after its last slice.
//   slot T e - 1       (the previous particle's last slice) x, v, xb of particle p are read and
//                      the running gbest position is latched for e's move (gpos_cur_q): e sees
//                      the results of e - GbestDelay and earlier (golden pso.hpp: the delayed
//                      gbest).
//   slot T e + T + L - 3   fb[p] is read (registered) for the compare.
//   slot T e + T + L - 2   the evaluator's output of e (its last slice, latency L - 1) is
//                      compared and written: x, v always; fb, xb, ub if it = 0 or cost < fb[p];
//                      the running gbest (the first evaluation, then strict <). This is the
//                      L-th stage of the cycle model.
//   after the feed, L drain slots: the last write at the second to last, ub[gbest] read at the
//   last; then one edge: tc_o <= step 0 of ub[gbest], done_o, has_prev <= 1. FinalCycles = 2
//   counts the start edge and this output edge.
//
// Pattern search (iterations MoveIterations + 1 .. Iterations; golden/alloc/pso.hpp): the
// candidate counter (step j, pair k, sign s), 0 at the start, advances with every particle of
// these iterations (s fastest, wrapping 3 -> 0 into k, 2 -> 0 into j, 2 -> 0); the offsets are
// +-delta on coordinates 3 j + PatternPairs[k], the signs PatternNeg[s], 0 elsewhere, with
// delta = PatternStepRaw >> l; the level l starts at 0 and rises by one after every
// PatternLevelIterations pattern iterations.
//
// Memories (tva_ram_1w1r: one write port, one registered read port, no reset; all five map to
// block RAM): x, v, xb (Particles x Dims coordinates), ub (Particles x Horizon x Wheels torques),
// fb (Particles costs). No address is read and written at the same edge. The ub read register is
// read only at the end of a solve, so it keeps the best plan as the next solve's warm start
// (particle 0: (u1, u2, u2), used only when has_prev).
`default_nettype none

module tva_swarm (
  input  logic                                                clk_i,
  input  logic                                                rst_ni,
  input  logic                                                clear_i,
  input  logic                                                start_i,
  // per-solve model (tva_pso_eval's layout), stable while busy_o
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::GammaW-1:0]  gamma_i,
  input  logic [(tva_cfg_pkg::Horizon-1)*tva_cfg_pkg::Wheels*tva_cfg_pkg::GmW-1:0] gm_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::MCoefW-1:0]  mc_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::XAccW-1:0]   xs_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::MzAccW-1:0] mzx_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::KlimW-1:0]   klim_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] tprev_i,
  input  logic [tva_cfg_pkg::TotalW-1:0]                      ttc_i,
  input  logic [tva_cfg_pkg::MzW-1:0]                         mzr_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] sca_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::EvalWordW-1:0]  rand_words_i,
  output logic                                                rand_next_o,
  output logic                                                busy_o,
  output logic                                                done_o,
  output logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] tc_o,
  output logic                                                iter_valid_o,
  output logic [$clog2(tva_cfg_pkg::Particles)-1:0]           iter_gbest_o,
  output logic [tva_cfg_pkg::CostW-1:0]                       iter_cost_o
);
  // ---------------------------------------------------------------- sizes and schedule
  localparam int P = tva_cfg_pkg::Particles;
  localparam int L = tva_cfg_pkg::EvalLatency;
  localparam int H = tva_cfg_pkg::Horizon;
  localparam int PIdxW = $clog2(P);
  localparam int T = tva_cfg_pkg::EvalInterval;
  localparam int DrainW = $clog2(L);
  localparam int ItW = $clog2(tva_cfg_pkg::Iterations + 1);
  localparam int PosVecW = tva_cfg_pkg::Dims * tva_cfg_pkg::PosW;
  localparam int VelVecW = tva_cfg_pkg::Dims * tva_cfg_pkg::VelW;
  localparam int StepW = tva_cfg_pkg::Wheels * tva_cfg_pkg::TorqueW;  // u(k+j), one step
  localparam int PlanW = H * StepW;
  localparam int PosW = tva_cfg_pkg::PosW;
  localparam int CostW = tva_cfg_pkg::CostW;

  localparam logic [DrainW-1:0] DrainLast = DrainW'(L - 1);  // the ub read
  localparam logic [PIdxW-1:0] PLast = PIdxW'(P - 1);
  localparam int SliceW = tva_cfg_pkg::EvalSliceW;
  localparam logic [SliceW-1:0] SliceLast = SliceW'(T - 1);
  localparam logic [ItW-1:0] ItLast = ItW'(tva_cfg_pkg::Iterations);
  localparam logic [ItW-1:0] ItMoveLast = ItW'(tva_cfg_pkg::MoveIterations);
  localparam int VelW = tva_cfg_pkg::VelW;
  localparam int KW = tva_cfg_pkg::PatternLevelIterations > 1 ? $clog2(tva_cfg_pkg::PatternLevelIterations) : 1;
  localparam int LvlW = tva_cfg_pkg::PatternLevels > 1 ? $clog2(tva_cfg_pkg::PatternLevels) : 1;
  localparam logic [KW-1:0] KLast = KW'(tva_cfg_pkg::PatternLevelIterations - 1);

  // The schedule (config.hpp): an iteration of T P slots, a swarm of (Iterations + 1) T P + L;
  // particle p's write (slot T e + T + L - 2) before its next read (slot T (e + P) - 1) and never
  // at the slot of a read; the gbest latch gives the golden model's delay; P a power of two (the
  // particle counter wraps); three coordinates per step, two slices per step (tva_pso_eval).
  if (tva_cfg_pkg::IterationCycles != T * P || tva_cfg_pkg::SwarmCycles != (tva_cfg_pkg::Iterations + 1) * T * P + L
      || T + L - 1 >= T * P || (L - 1) % T == 0 || tva_cfg_pkg::GbestDelay != (T + L + T - 1) / T
      || (1 << PIdxW) != P || tva_cfg_pkg::Dims != 3 * H || T != 2 * H) begin : g_bad_schedule
    $error("tva_swarm: the schedule of hls/alloc/cycle_model.hpp (IterationCycles = T P, SwarmCycles, GbestDelay = ceil((T + L) / T), P a power of two > (T + L - 1) / T)");
  end

  // Evaluator modes (tva_pso_eval in_mode_i).
  localparam logic [1:0] ModeMove = 2'(tva_cfg_pkg::EvalModeMove);
  localparam logic [1:0] ModeInitRandom = 2'(tva_cfg_pkg::EvalModeInitRandom);
  localparam logic [1:0] ModeInitGiven = 2'(tva_cfg_pkg::EvalModeInitGiven);
  localparam logic [1:0] ModePattern = 2'(tva_cfg_pkg::EvalModePattern);
  if (tva_cfg_pkg::PatternMovesPerStep != tva_cfg_pkg::PatternPairsN * tva_cfg_pkg::PatternSignsN
      || tva_cfg_pkg::PatternPairsN != 3 || tva_cfg_pkg::PatternSignsN != 4) begin : g_bad_pattern
    $error("tva_swarm: the pattern candidate counter has 3 pairs x 4 signs per step");
  end

  // Warm-start particles in the order of PsoMpcT::swarm(): 0 previous plan, 1 t_prev, 2 SCA.
  localparam logic [PIdxW-1:0] WarmPrev = PIdxW'(0);
  localparam logic [PIdxW-1:0] WarmTprev = PIdxW'(1);
  localparam logic [PIdxW-1:0] WarmSca = PIdxW'(2);

  // ---------------------------------------------------------------- control state
  typedef enum logic [1:0] {StIdle, StFeed, StDrain, StOut} state_e;
  state_e state_d, state_q;
  logic [DrainW-1:0] drain_d, drain_q;
  logic [PIdxW-1:0] pid_d, pid_q;    // the particle fed at this slot (StFeed)
  logic [SliceW-1:0] sl_d, sl_q;     // its slice
  logic [ItW-1:0] it_d, it_q;        // its iteration
  logic has_prev_d, has_prev_q;
  logic done_d, done_q;
  logic iter_valid_d, iter_valid_q;
  logic out_first_d, out_first_q;    // the evaluator's next outputs are iteration 0's
  logic feed_last;                   // the last slice of a particle is fed at this slot

  // Evaluator outputs (declared here for the control).
  logic out_valid;
  logic [$clog2(tva_cfg_pkg::Particles)-1:0] out_idx;

  assign feed_last = state_q == StFeed && sl_q == SliceLast;

  always_comb begin
    state_d = state_q;
    drain_d = drain_q;
    pid_d = pid_q;
    sl_d = sl_q;
    it_d = it_q;
    done_d = 1'b0;
    out_first_d = out_first_q;
    iter_valid_d = out_valid && out_idx == PLast;
    if (out_valid && out_idx == PLast) out_first_d = 1'b0;
    unique case (state_q)
      StIdle: begin
        if (start_i) begin
          state_d = StFeed;
          pid_d = '0;
          sl_d = '0;
          it_d = '0;
          out_first_d = 1'b1;
        end
      end
      StFeed: begin
        if (sl_q == SliceLast) begin
          sl_d = '0;
          pid_d = pid_q + PIdxW'(1);  // wraps to 0 after P - 1
          if (pid_q == PLast) begin
            if (it_q == ItLast) begin
              state_d = StDrain;
              drain_d = '0;
            end else begin
              it_d = it_q + ItW'(1);
            end
          end
        end else begin
          sl_d = sl_q + SliceW'(1);
        end
      end
      StDrain: begin
        if (drain_q == DrainLast) state_d = StOut;
        else drain_d = drain_q + DrainW'(1);
      end
      StOut: begin
        state_d = StIdle;
        done_d = 1'b1;
      end
      default: state_d = StIdle;
    endcase
    // clear_i forgets the previous plan, also at the edge that would store a new one.
    has_prev_d = clear_i ? 1'b0 : (state_q == StOut ? 1'b1 : has_prev_q);
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      drain_q <= '0;
      pid_q <= '0;
      sl_q <= '0;
      it_q <= '0;
      has_prev_q <= 1'b0;
      done_q <= 1'b0;
      iter_valid_q <= 1'b0;
      out_first_q <= 1'b0;
    end else begin
      state_q <= state_d;
      drain_q <= drain_d;
      pid_q <= pid_d;
      sl_q <= sl_d;
      it_q <= it_d;
      has_prev_q <= has_prev_d;
      done_q <= done_d;
      iter_valid_q <= iter_valid_d;
      out_first_q <= out_first_d;
    end
  end

  logic first_iter, pattern_iter;
  assign first_iter = it_q == '0;
  assign pattern_iter = it_q > ItMoveLast;

  // ---------------------------------------------------------------- pattern candidate
  logic [1:0] pj_q, pk_q, ps_q;  // step j (0..2), pair k (0..2), sign pair s (0..3)
  logic [KW-1:0] pkc_q;          // pattern iterations done at this level
  logic [LvlW-1:0] lvl_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pj_q <= '0;
      pk_q <= '0;
      ps_q <= '0;
      pkc_q <= '0;
      lvl_q <= '0;
    end else if (state_q == StIdle && start_i) begin
      pj_q <= '0;
      pk_q <= '0;
      ps_q <= '0;
      pkc_q <= '0;
      lvl_q <= '0;
    end else if (feed_last && pattern_iter) begin
      ps_q <= ps_q + 2'd1;
      if (ps_q == 2'd3) begin
        pk_q <= pk_q == 2'd2 ? 2'd0 : pk_q + 2'd1;
        if (pk_q == 2'd2) pj_q <= pj_q == 2'(H - 1) ? 2'd0 : pj_q + 2'd1;
      end
      if (pid_q == PLast) begin  // the end of a pattern iteration
        pkc_q <= pkc_q == KLast ? '0 : pkc_q + KW'(1);
        if (pkc_q == KLast) lvl_q <= lvl_q + LvlW'(1);
      end
    end
  end
  if (H != 3) begin : g_bad_pattern_steps
    $error("tva_swarm: the pattern step counter counts 3 horizon steps");
  end

  logic [VelW-1:0] pdelta, pndelta;
  logic [tva_cfg_pkg::Dims*VelW-1:0] poff;  // the candidate's offsets, coordinate d at [VelW d +: VelW]
  logic [1:0] pd1, pd2;
  logic pneg1, pneg2;
  logic [3:0] pc1, pc2;  // the two coordinates the candidate moves: 3 j + d1, 3 j + d2
  always_comb begin
    pdelta = tva_cfg_pkg::PatternStepRaw >> lvl_q;
    pndelta = -pdelta;
    pd1 = tva_cfg_pkg::PatternPairs[{pk_q, 2'd0} +: 2];
    pd2 = tva_cfg_pkg::PatternPairs[{pk_q, 2'd2} +: 2];
    pneg1 = tva_cfg_pkg::PatternNeg[{ps_q, 1'b0}];
    pneg2 = tva_cfg_pkg::PatternNeg[{ps_q, 1'b1}];
    pc1 = {pj_q, 1'b0} + {2'b0, pj_q} + {2'b0, pd1};
    pc2 = {pj_q, 1'b0} + {2'b0, pj_q} + {2'b0, pd2};
    for (int d = 0; d < tva_cfg_pkg::Dims; d++) begin
      if (pc1 == 4'(d)) poff[d*VelW +: VelW] = pneg1 ? pndelta : pdelta;
      else if (pc2 == 4'(d)) poff[d*VelW +: VelW] = pneg2 ? pndelta : pdelta;
      else poff[d*VelW +: VelW] = '0;
    end
  end

  // ---------------------------------------------------------------- memories
  logic [PIdxW-1:0] pt_raddr;  // x, v, xb: the particle that enters at the next edge
  logic pt_re;
  logic [PosVecW-1:0] x_rdata, xb_rdata;
  logic [VelVecW-1:0] v_rdata;
  logic fb_re;
  logic [PIdxW-1:0] fb_raddr;
  logic [CostW-1:0] fb_rdata;
  logic ub_re;
  logic [PlanW-1:0] ub_rdata;

  // Evaluator outputs.
  logic [PosVecW-1:0] out_x;
  logic [VelVecW-1:0] out_v;
  logic [PlanW-1:0] out_u;
  logic [CostW-1:0] out_cost;
  logic improve;

  // Running gbest (every result so far).
  logic upd_g;
  logic [PIdxW-1:0] g_run_q;
  logic [CostW-1:0] fg_run_q;
  logic [PosVecW-1:0] gpos_run_q;

  logic next_valid;
  logic [PIdxW-1:0] next_idx;
  logic in_valid;  // a particle's slice enters the evaluator
  assign in_valid = state_q == StFeed;
  always_comb begin
    // At a particle's last slice, for the one that enters next (p + 1, or 0 of the next
    // iteration); only where a MOVE or PATTERN follows (iteration 0 does not read positions).
    pt_raddr = pid_q + PIdxW'(1);
    pt_re = feed_last && (!first_iter || pid_q == PLast) && !(it_q == ItLast && pid_q == PLast);
    // fb[p] one edge before particle p leaves the evaluator (iteration 0 writes it unread)
    fb_raddr = next_idx;
    fb_re = next_valid && !out_first_q;
    ub_re = state_q == StDrain && drain_q == DrainLast;
  end

  tva_ram_1w1r #(.Width(PosVecW), .Depth(P)) u_x_mem (
    .clk_i, .we_i(out_valid), .waddr_i(out_idx), .wdata_i(out_x),
    .re_i(pt_re), .raddr_i(pt_raddr), .rdata_o(x_rdata));
  tva_ram_1w1r #(.Width(VelVecW), .Depth(P)) u_v_mem (
    .clk_i, .we_i(out_valid), .waddr_i(out_idx), .wdata_i(out_v),
    .re_i(pt_re), .raddr_i(pt_raddr), .rdata_o(v_rdata));
  tva_ram_1w1r #(.Width(PosVecW), .Depth(P)) u_xb_mem (
    .clk_i, .we_i(improve), .waddr_i(out_idx), .wdata_i(out_x),
    .re_i(pt_re), .raddr_i(pt_raddr), .rdata_o(xb_rdata));
  tva_ram_1w1r #(.Width(CostW), .Depth(P)) u_fb_mem (
    .clk_i, .we_i(improve), .waddr_i(out_idx), .wdata_i(out_cost),
    .re_i(fb_re), .raddr_i(fb_raddr), .rdata_o(fb_rdata));
  tva_ram_1w1r #(.Width(PlanW), .Depth(P)) u_ub_mem (
    .clk_i, .we_i(improve), .waddr_i(out_idx), .wdata_i(out_u),
    .re_i(ub_re), .raddr_i(g_run_q), .rdata_o(ub_rdata));

  // ---------------------------------------------------------------- warm starts (iteration 0)
  // Particle 0: the previous best plan shifted (u1, u2, u2), held in the ub read register since
  // the end of the previous solve; 1: t_prev over the horizon; 2: the SCA allocation.
  logic [PIdxW-1:0] in_idx;
  logic [PlanW-1:0] warm_plan;
  logic [PosVecW-1:0] warm_x;  // a b c per step (Dims = 3 Horizon, tva_pso_eval)
  logic warm_given;

  assign in_idx = pid_q;

  for (genvar j = 0; j < H; j++) begin : g_warm
    localparam int Src = j + 1 < H ? j + 1 : H - 1;  // shifted step of the previous plan
    always_comb begin
      unique case (in_idx)
        WarmPrev: warm_plan[j*StepW +: StepW] = ub_rdata[Src*StepW +: StepW];
        WarmTprev: warm_plan[j*StepW +: StepW] = tprev_i;
        default: warm_plan[j*StepW +: StepW] = sca_i;
      endcase
    end
    // torques_to_coords (the evaluator's write-back unit): a, b, c of step j.
    tva_eval_t2c u_t2c (
      .t_i(warm_plan[j*StepW +: StepW]),
      .a_o(warm_x[(3*j+0)*PosW +: PosW]),
      .b_o(warm_x[(3*j+1)*PosW +: PosW]),
      .c_o(warm_x[(3*j+2)*PosW +: PosW]));
  end

  assign warm_given = (in_idx == WarmPrev && has_prev_q) || in_idx == WarmTprev || in_idx == WarmSca;

  // ---------------------------------------------------------------- evaluator
  logic [1:0] in_mode;
  logic [PosVecW-1:0] in_x;
  logic [PosVecW-1:0] gpos_cur_d, gpos_cur_q;  // gbest position of the previous iteration

  assign in_mode = first_iter ? (warm_given ? ModeInitGiven : ModeInitRandom)
                              : (pattern_iter ? ModePattern : ModeMove);
  assign in_x = first_iter ? warm_x : x_rdata;
  logic [VelVecW-1:0] in_v;
  assign in_v = pattern_iter ? poff : v_rdata;
  assign rand_next_o = in_valid && sl_q == SliceLast;  // one draw per particle, after its last slice

  tva_pso_eval u_eval (
    .clk_i,
    .rst_ni,
    .gamma_i,
    .gm_i,
    .mc_i,
    .xs_i,
    .mzx_i,
    .klim_i,
    .tprev_i,
    .ttc_i,
    .mzr_i,
    .in_valid_i(in_valid),
    .in_slice_i(sl_q),
    .in_mode_i(in_mode),
    .in_idx_i(in_idx),
    .x_i(in_x),
    .xb_i(xb_rdata),
    .xg_i(gpos_cur_q),
    .v_i(in_v),
    .words_i(rand_words_i),
    .next_valid_o(next_valid),
    .next_idx_o(next_idx),
    .out_valid_o(out_valid),
    .out_idx_o(out_idx),
    .x_o(out_x),
    .v_o(out_v),
    .u_o(out_u),
    .cost_o(out_cost)
  );

  // ---------------------------------------------------------------- personal and global bests
  // At the evaluator's output (the L-th stage): pbest when it = 0 or cost < fb[p] (strict);
  // running gbest: the first result, then strict < in order. A result that does not improve
  // its pbest cannot become gbest (its pbest, committed earlier, is >= the running gbest cost),
  // so "improved and cost < running" is the C++ commit's "fb[p] < fg" on the updated pbest.
  // The output's iteration is out_first_q's (the feed may be an iteration ahead).

  assign improve = out_valid && (out_first_q || out_cost < fb_rdata);
  assign upd_g = improve && ((out_first_q && out_idx == '0) || out_cost < fg_run_q);
  // Latched at each particle's last slice for the next particle's move (held over its slices).
  assign gpos_cur_d = feed_last ? gpos_run_q : gpos_cur_q;

  // Datapath registers (not reset, rtl/README.md): every one is written before it is read.
  always_ff @(posedge clk_i) begin
    if (upd_g) begin
      g_run_q <= out_idx;
      fg_run_q <= out_cost;
      gpos_run_q <= out_x;
    end
    gpos_cur_q <= gpos_cur_d;
  end

  // ---------------------------------------------------------------- outputs
  logic [StepW-1:0] tc_q;
  always_ff @(posedge clk_i) begin
    if (state_q == StOut) tc_q <= ub_rdata[0 +: StepW];
  end

  assign busy_o = state_q != StIdle;
  assign done_o = done_q;
  assign tc_o = tc_q;
  assign iter_valid_o = iter_valid_q;
  assign iter_gbest_o = g_run_q;
  assign iter_cost_o = fg_run_q;

`ifndef SYNTHESIS
  // The evaluator's output stream is the schedule above: evaluation e at slot T e + T + L - 2.
  int unsigned sim_slot, sim_outs;
  always_ff @(posedge clk_i) begin
    if (state_q == StIdle) begin
      sim_slot <= 0;
      sim_outs <= 0;
    end else begin
      sim_slot <= sim_slot + 1;
      if (out_valid) sim_outs <= sim_outs + 1;
    end
    if (rst_ni && out_valid) begin
      assert (state_q != StIdle && state_q != StOut && sim_slot == T * sim_outs + T + L - 2
              && out_idx == PIdxW'(sim_outs % P))
        else $error("tva_swarm: evaluator output %0d (particle %0d) at slot %0d", sim_outs, out_idx, sim_slot);
    end
  end
`endif
endmodule

`default_nettype wire
