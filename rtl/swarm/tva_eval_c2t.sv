// tva_eval_c2t.sv - coords_to_torques() of hls/alloc/pso_mpc.hpp for one step (combinational):
// Hadamard coordinates (a, b, c) -> wheel torques, bit for bit.
//   q = Tt_c / 4;  FL = q + (b - a - c)/2,  FR = q + (a + b + c)/2,  RL = q + (c - a - b)/2,
//   each rounded into C2tRawT;  RR = C2tRawT(Tt_c - ((FL + FR) + RL)) (the plan sums to Tt_c);
//   then every torque clamped to +-Te_max (TorqueT).
// Output t_o: wheel i (FL FR RL RR) at [i*TorqueW +: TorqueW]. No multipliers.
`default_nettype none

module tva_eval_c2t (
  input  logic [tva_cfg_pkg::TotalW-1:0]                      ttc_i,
  input  logic [tva_cfg_pkg::PosW-1:0]                        a_i,
  input  logic [tva_cfg_pkg::PosW-1:0]                        b_i,
  input  logic [tva_cfg_pkg::PosW-1:0]                        c_i,
  output logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] t_o
);
  localparam int Wheels = tva_cfg_pkg::Wheels;
  localparam int PosW = tva_cfg_pkg::PosW, PosF = tva_cfg_pkg::PosF;
  localparam int TotalW = tva_cfg_pkg::TotalW, TotalF = tva_cfg_pkg::TotalF;
  localparam int TotalI = TotalW - TotalF;
  localparam int TorqueW = tva_cfg_pkg::TorqueW, TorqueF = tva_cfg_pkg::TorqueF;
  localparam int QW = tva_cfg_pkg::QuarterW, QF = tva_cfg_pkg::QuarterF, QI = QW - QF;
  localparam int RawW = tva_cfg_pkg::C2tRawW, RawF = tva_cfg_pkg::C2tRawF, RawI = RawW - RawF;
  // Tt_c x 1/4 (the constant FourthT, raw 1): the pattern of Tt_c with FourthF more fraction
  // bits, held in QuarterT (which QuarterF must equal for the pattern to be kept as it is).
  if (QF != TotalF + tva_cfg_pkg::FourthF) begin : g_bad_quarter
    $error("tva_eval_c2t: QuarterF must be TotalF + FourthF");
  end
  // (+-a +-b +-c): two subtractions/additions of PosT, 2 more integer bits; x 1/2 (raw 1):
  // HalfF more fraction bits, same pattern.
  localparam int HW = PosW + 2, HF = PosF + tva_cfg_pkg::HalfF, HI = HW - HF;
  // q + h: one more integer bit than the wider
  localparam int SF = (QF > HF) ? QF : HF;
  localparam int SI = ((QI > HI) ? QI : HI) + 1;
  localparam int SW = SI + SF;
  // Tt_c - ((FL + FR) + RL)
  localparam int RrF = (TotalF > RawF) ? TotalF : RawF;
  localparam int RrI = ((TotalI > RawI + 2) ? TotalI : RawI + 2) + 1;
  localparam int RrW = RrI + RrF;
  // clamp compare at the finer of the two scales
  localparam int CF = (RawF > TorqueF) ? RawF : TorqueF;
  localparam int CW = ((RawI > TorqueW - TorqueF) ? RawI : TorqueW - TorqueF) + CF;

  logic signed [QW-1:0] q;
  logic signed [HW-1:0] h_fl, h_fr, h_rl;
  logic signed [SW-1:0] s_fl, s_fr, s_rl;
  logic [RawW-1:0] raw_fl, raw_fr, raw_rl, raw_rr;
  logic signed [RrW-1:0] s_rr;
  logic [Wheels*RawW-1:0] raw;

  assign q = QW'($signed(ttc_i));
  assign h_fl = HW'($signed(b_i)) - HW'($signed(a_i)) - HW'($signed(c_i));
  assign h_fr = HW'($signed(a_i)) + HW'($signed(b_i)) + HW'($signed(c_i));
  assign h_rl = HW'($signed(c_i)) - HW'($signed(a_i)) - HW'($signed(b_i));
  assign s_fl = (SW'(q) <<< (SF - QF)) + (SW'(h_fl) <<< (SF - HF));
  assign s_fr = (SW'(q) <<< (SF - QF)) + (SW'(h_fr) <<< (SF - HF));
  assign s_rl = (SW'(q) <<< (SF - QF)) + (SW'(h_rl) <<< (SF - HF));
  tva_fx_quant #(.InW(SW), .InF(SF), .InS(1'b1), .OutW(RawW), .OutF(RawF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_fl (.a_i(s_fl), .y_o(raw_fl));
  tva_fx_quant #(.InW(SW), .InF(SF), .InS(1'b1), .OutW(RawW), .OutF(RawF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_fr (.a_i(s_fr), .y_o(raw_fr));
  tva_fx_quant #(.InW(SW), .InF(SF), .InS(1'b1), .OutW(RawW), .OutF(RawF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_rl (.a_i(s_rl), .y_o(raw_rl));
  assign s_rr = (RrW'($signed(ttc_i)) <<< (RrF - TotalF))
              - (((RrW'($signed(raw_fl)) + RrW'($signed(raw_fr))) + RrW'($signed(raw_rl))) <<< (RrF - RawF));
  tva_fx_quant #(.InW(RrW), .InF(RrF), .InS(1'b1), .OutW(RawW), .OutF(RawF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_rr (.a_i(s_rr), .y_o(raw_rr));
  assign raw = {raw_rr, raw_rl, raw_fr, raw_fl};

  // box clamp: raw > te ? te : raw < -te ? -te : TorqueT(raw)
  logic signed [CW-1:0] te_a, nte_a;
  assign te_a = CW'($signed(tva_cfg_pkg::TeMaxRaw)) <<< (CF - TorqueF);
  assign nte_a = -te_a;
  for (genvar i = 0; i < Wheels; i++) begin : g_wheel
    logic signed [CW-1:0] r_a;
    logic [TorqueW-1:0] r_t, t_c;
    assign r_a = CW'($signed(raw[i*RawW +: RawW])) <<< (CF - RawF);
    tva_fx_quant #(.InW(RawW), .InF(RawF), .InS(1'b1), .OutW(TorqueW), .OutF(TorqueF),
                     .OutS(1'b1), .Round(1), .Sat(1'b1)) u_q_t (.a_i(raw[i*RawW +: RawW]), .y_o(r_t));
    always_comb begin
      if (r_a > te_a) begin
        t_c = tva_cfg_pkg::TeMaxRaw;
      end else if (r_a < nte_a) begin
        t_c = TorqueW'(-$signed(tva_cfg_pkg::TeMaxRaw));
      end else begin
        t_c = r_t;
      end
    end
    assign t_o[i*TorqueW +: TorqueW] = t_c;
  end
endmodule

`default_nettype wire
