// tva_eval_move.sv - evaluator stages 1-2 for ONE coordinate: the PSO move (move_particle), the
// initial position (init_position) or the pattern-search position (offset_position) of
// hls/alloc/pso_mpc.hpp, bit for bit.
//
//   stage 1  r1 = word[hi], r2 = word[lo] (RandT); c1r1 = AccelT(c1 r1), c2r2 = AccelT(c2 r2);
//            w v; xb - x, xg - x; INIT_RANDOM: PosT(lo + R r1)
//   stage 2  vn = w v + c1r1 (xb - x) + c2r2 (xg - x); v' = clamp(vn, +-vmax) as VelT;
//            x' = clamp(x + v', [lo, hi]) as PosT.  INIT modes: v' = 0, x' = lo + R r1 or x.
//            PATTERN: v' = v (the offset), x' = clamp(xg + v, [lo, hi]) (the same adder and clamp).
// Inputs are sampled at edge k; x_o / v_o hold the result after edge k + 1 (latency 2). Datapath
// registers only (no reset). Modes: tva_cfg_pkg::EvalMode* (move, random init, given position,
// pattern).
//
// Multipliers: c1 r1 or R r1 (one 18 b x 16 b product: the constant chosen by the mode), c2 r2
// (18 b x 16 b) and w v (18 b x 18 b) are products by package constants (one 18x18 multiplier
// each); c1r1 (xb - x) and c2r2 (xg - x) are 18 b
// unsigned x 19 b signed: one 18x18 multiplier on the low 18 bits and a subtraction for the sign
// bit (tva_mul_limbs). An unsigned factor enters a signed product zero-extended by one bit; the
// 18x18 multipliers of Stratix III take unsigned operands directly (sign control per operand).
`default_nettype none

module tva_eval_move (
  input  logic                                 clk_i,
  input  logic [1:0]                           mode_i,
  input  logic [tva_cfg_pkg::EvalWordW-1:0]    word_i,
  input  logic [tva_cfg_pkg::PosW-1:0]         x_i,
  input  logic [tva_cfg_pkg::PosW-1:0]         xb_i,
  input  logic [tva_cfg_pkg::PosW-1:0]         xg_i,
  input  logic [tva_cfg_pkg::VelW-1:0]         v_i,
  output logic [tva_cfg_pkg::PosW-1:0]         x_o,
  output logic [tva_cfg_pkg::VelW-1:0]         v_o
);
  localparam int PosW = tva_cfg_pkg::PosW, PosF = tva_cfg_pkg::PosF;
  localparam int VelW = tva_cfg_pkg::VelW, VelF = tva_cfg_pkg::VelF;
  localparam int RandW = tva_cfg_pkg::RandW, RandF = tva_cfg_pkg::RandF;
  localparam int AccelW = tva_cfg_pkg::AccelW, AccelF = tva_cfg_pkg::AccelF;
  localparam int InertiaW = tva_cfg_pkg::InertiaW, InertiaF = tva_cfg_pkg::InertiaF;
  localparam int RangeW = tva_cfg_pkg::RangeW;
  localparam int WordW = tva_cfg_pkg::EvalWordW;
  localparam int PosI = PosW - PosF, VelI = VelW - VelF;

  // ---- widths by the ac_fixed result rules (a * b: W1 + W2 bits, F1 + F2 fraction bits;
  //      a +- b: one integer bit more than the wider, max(F1, F2) fraction bits). An unsigned
  //      factor is zero-extended by one bit to enter a signed product.
  localparam int CrW = AccelW + RandW, CrF = AccelF + RandF;          // c r, unsigned
  localparam int IvW = InertiaW + 1 + VelW, IvF = InertiaF + VelF;     // w v
  localparam int DxW = PosW + 1, DxF = PosF;                           // xb - x
  localparam int PW = AccelW + 1 + DxW, PF = AccelF + DxF;             // c r (xb - x)
  localparam int VnF = (IvF > PF) ? IvF : PF;
  localparam int VnI = ((IvW - IvF > PW - PF) ? IvW - IvF : PW - PF) + 2;
  localparam int VnW = VnI + VnF;                                       // vn
  localparam int XnF = (PosF > VelF) ? PosF : VelF;
  localparam int XnI = ((PosI > VelI) ? PosI : VelI) + 1;
  localparam int XnW = XnI + XnF;                                       // x + v'
  localparam int RuW = RangeW + RandW, RuF = RandF;                     // R u, unsigned
  localparam int IniF = (PosF > RuF) ? PosF : RuF;
  localparam int IniI = ((PosI > RuW - RuF + 1) ? PosI : RuW - RuF + 1) + 1;
  localparam int IniW = IniI + IniF;                                    // lo + R u

  localparam logic [RangeW-1:0] Range = RangeW'(tva_cfg_pkg::PosRangeInt);
  if (RangeW > AccelW || RuW > CrW) begin : g_bad_shared
    $error("tva_eval_move: R must fit the multiplier of c1 r1");
  end

  // ---------------------------------------------------------------- stage 1
  logic [RandW-1:0] r1, r2;
  logic [CrW-1:0] c1r1_full, c2r2_full;
  logic [AccelW-1:0] c1r1_d, c2r2_d, c1r1_q, c2r2_q;
  logic signed [IvW-1:0] iv_d, iv_q;
  logic signed [DxW-1:0] db_d, dg_d, db_q, dg_q;
  logic [RuW-1:0] ru;
  logic signed [IniW-1:0] ini_sum;
  logic [PosW-1:0] xini_d, xini_q, x1_q;
  logic [VelW-1:0] v1_q;
  logic [1:0] mode_q;
  logic pattern_in;
  assign pattern_in = mode_i == 2'(tva_cfg_pkg::EvalModePattern);

  assign r1 = word_i[WordW-1 -: RandW];
  assign r2 = word_i[RandW-1:0];
  // c1 r1 (MOVE) and R r1 (INIT_RANDOM) on one multiplier: the modes exclude each other
  logic [CrW-1:0] k1r1;
  logic [AccelW-1:0] k1;
  assign k1 = (mode_i == 2'(tva_cfg_pkg::EvalModeInitRandom)) ? AccelW'(Range) : AccelW'(tva_cfg_pkg::C1Raw);
  assign k1r1 = k1 * r1;
  assign c1r1_full = k1r1;
  assign c2r2_full = AccelW'(tva_cfg_pkg::C2Raw) * r2;
  tva_fx_quant #(.InW(CrW), .InF(CrF), .InS(1'b0), .OutW(AccelW), .OutF(AccelF), .OutS(1'b0),
                   .Round(1), .Sat(1'b1)) u_q_c1r1 (.a_i(c1r1_full), .y_o(c1r1_d));
  tva_fx_quant #(.InW(CrW), .InF(CrF), .InS(1'b0), .OutW(AccelW), .OutF(AccelF), .OutS(1'b0),
                   .Round(1), .Sat(1'b1)) u_q_c2r2 (.a_i(c2r2_full), .y_o(c2r2_d));
  assign iv_d = $signed({1'b0, tva_cfg_pkg::InertiaRaw}) * $signed(v_i);
  assign db_d = DxW'($signed(xb_i)) - DxW'($signed(x_i));
  assign dg_d = DxW'($signed(xg_i)) - DxW'($signed(x_i));
  // init_position: lo + R u, u = r1 (the high half of the word)
  assign ru = k1r1[RuW-1:0];  // R r1 < 2^RuW
  assign ini_sum = (IniW'($signed(tva_cfg_pkg::PosLoRaw)) <<< (IniF - PosF))
                 + ($signed(IniW'(ru)) <<< (IniF - RuF));
  tva_fx_quant #(.InW(IniW), .InF(IniF), .InS(1'b1), .OutW(PosW), .OutF(PosF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_ini (.a_i(ini_sum), .y_o(xini_d));

  always_ff @(posedge clk_i) begin
    mode_q <= mode_i;
    c1r1_q <= c1r1_d;
    c2r2_q <= c2r2_d;
    iv_q   <= iv_d;
    db_q   <= db_d;
    dg_q   <= dg_d;
    xini_q <= xini_d;
    x1_q   <= pattern_in ? xg_i : x_i;  // the base of x' (PATTERN: the global best)
    v1_q   <= v_i;
  end

  // ---------------------------------------------------------------- stage 2
  logic signed [PW-1:0] pb, pg;
  logic signed [VnW-1:0] vn, vmax_a, nvmax_a;
  logic [VelW-1:0] vq, vc, vs;
  logic signed [XnW-1:0] xn, hi_a, lo_a;
  logic [PosW-1:0] xq, xc, x2_d;
  logic [VelW-1:0] v2_d;

  // c r (xb - x): 18 b unsigned by 19 b signed on one 18x18 multiplier and an adder
  // (tva_mul_limbs), exact
  logic [PW-2:0] pb_y, pg_y;
  tva_mul_limbs #(.AW(AccelW), .AS(1'b0), .BW(DxW), .BS(1'b1))
    u_mul_b (.a_i(c1r1_q), .b_i(db_q), .y_o(pb_y));
  tva_mul_limbs #(.AW(AccelW), .AS(1'b0), .BW(DxW), .BS(1'b1))
    u_mul_g (.a_i(c2r2_q), .b_i(dg_q), .y_o(pg_y));
  assign pb = PW'($signed(pb_y));
  assign pg = PW'($signed(pg_y));
  assign vn = (VnW'(iv_q) <<< (VnF - IvF)) + (VnW'(pb) <<< (VnF - PF)) + (VnW'(pg) <<< (VnF - PF));
  assign vmax_a = VnW'($signed(tva_cfg_pkg::VmaxRaw)) <<< (VnF - VelF);
  assign nvmax_a = -vmax_a;
  tva_fx_quant #(.InW(VnW), .InF(VnF), .InS(1'b1), .OutW(VelW), .OutF(VelF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_vn (.a_i(vn), .y_o(vq));
  always_comb begin
    if (vn > vmax_a) begin
      vc = tva_cfg_pkg::VmaxRaw;
    end else if (vn < nvmax_a) begin
      vc = VelW'(-$signed(tva_cfg_pkg::VmaxRaw));
    end else begin
      vc = vq;
    end
  end

  assign vs = mode_q == 2'(tva_cfg_pkg::EvalModePattern) ? v1_q : vc;
  assign xn = (XnW'($signed(x1_q)) <<< (XnF - PosF)) + (XnW'($signed(vs)) <<< (XnF - VelF));
  assign hi_a = XnW'($signed(tva_cfg_pkg::PosHiRaw)) <<< (XnF - PosF);
  assign lo_a = XnW'($signed(tva_cfg_pkg::PosLoRaw)) <<< (XnF - PosF);
  tva_fx_quant #(.InW(XnW), .InF(XnF), .InS(1'b1), .OutW(PosW), .OutF(PosF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_xn (.a_i(xn), .y_o(xq));
  always_comb begin
    if (xn > hi_a) begin
      xc = tva_cfg_pkg::PosHiRaw;
    end else if (xn < lo_a) begin
      xc = tva_cfg_pkg::PosLoRaw;
    end else begin
      xc = xq;
    end
  end

  always_comb begin
    unique case (mode_q)
      2'(tva_cfg_pkg::EvalModeMove), 2'(tva_cfg_pkg::EvalModePattern): begin
        x2_d = xc;
        v2_d = vs;
      end
      2'(tva_cfg_pkg::EvalModeInitRandom): begin
        x2_d = xini_q;
        v2_d = '0;
      end
      default: begin  // EvalModeInitGiven: the given position, v = 0
        x2_d = x1_q;
        v2_d = '0;
      end
    endcase
  end

  always_ff @(posedge clk_i) begin
    x_o <= x2_d;
    v_o <= v2_d;
  end
endmodule

`default_nettype wire
