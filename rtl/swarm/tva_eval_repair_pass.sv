// tva_eval_repair_pass.sv - one pass of repair() of hls/alloc/pso_mpc.hpp for one step
// (combinational), bit for bit:
//   r = RepRT(Tt_c - ((t0 + t1) + (t2 + t3)));  free_i = (r > 0 and t_i < Te) or (r < 0 and t_i > -Te);
//   n = number of free wheels; delta = RepDeltaT(r (1/n)) (1/n = RecipN<n>Raw, toward zero);
//   first = RepRT(r - delta (n - 1)); the first free wheel (order FL FR RL RR) takes first, the
//   other free wheels delta; each moved torque is clamped to +-Te_max.
// Torques t_i at [i*TorqueW +: TorqueW]. Multipliers: r (1/n) is a product by one of the four
// package constants RecipN1..4Raw selected by n (22 b x 18 b: one 18x18 multiplier on r's low
// 18 bits and shifted adds for its top 4, tva_mul_limbs; with MulSmallW = 0 a second multiplier
// for the top 4 bits instead, five logic levels fewer); delta (n - 1) is a shift-add
// (n - 1 <= 3).
`default_nettype none

module tva_eval_repair_pass #(
  parameter int MulSmallW = 4  // tva_mul_limbs SmallW of r (1/n): top limbs up to this width in logic
) (
  input  logic [tva_cfg_pkg::TotalW-1:0]                      ttc_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] t_i,
  output logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] t_o
);
  localparam int Wheels = tva_cfg_pkg::Wheels;
  localparam int TotalW = tva_cfg_pkg::TotalW, TotalF = tva_cfg_pkg::TotalF;
  localparam int TotalI = TotalW - TotalF;
  localparam int TorqueW = tva_cfg_pkg::TorqueW, TorqueF = tva_cfg_pkg::TorqueF;
  localparam int TorqueI = TorqueW - TorqueF;
  localparam int RW = tva_cfg_pkg::RepRW, RF = tva_cfg_pkg::RepRF;
  localparam int DW = tva_cfg_pkg::RepDeltaW, DF = tva_cfg_pkg::RepDeltaF;
  localparam int StW = tva_cfg_pkg::RepStepW, StF = tva_cfg_pkg::RepStepF;
  localparam int NW = tva_cfg_pkg::RecipNW, NF = tva_cfg_pkg::RecipNF;
  localparam int CntW = tva_cfg_pkg::RepCountW;
  // widths by the ac_fixed result rules
  localparam int SumW = TorqueW + 2;                                   // (t0 + t1) + (t2 + t3)
  localparam int ResF = (TotalF > TorqueF) ? TotalF : TorqueF;         // Tt_c - sum
  localparam int ResI = ((TotalI > SumW - TorqueF) ? TotalI : SumW - TorqueF) + 1;
  localparam int ResW = ResI + ResF;
  localparam int PW = RW + NW + 1, PF = RF + NF;                       // r (1/n), 1/n unsigned
  localparam int MW = DW + CntW + 1, MF = DF;                          // delta (n - 1)
  localparam int FiF = (RF > MF) ? RF : MF;                            // r - delta (n - 1)
  localparam int FiI = ((RW - RF > MW - MF) ? RW - RF : MW - MF) + 1;
  localparam int FiW = FiI + FiF;
  // t + share, the share in RepRT: StepT must hold it with the pattern kept
  if (StF != ((TorqueF > RF) ? TorqueF : RF)) begin : g_bad_step
    $error("tva_eval_repair_pass: RepStepF must be max(TorqueF, RepRF)");
  end
  localparam int CF = (StF > TorqueF) ? StF : TorqueF;                 // clamp compare scale
  localparam int CW = ((StW - StF > TorqueI) ? StW - StF : TorqueI) + CF;

  // ---- residual
  logic signed [SumW-1:0] sum;
  logic signed [ResW-1:0] res;
  logic [RW-1:0] r;
  assign sum = (SumW'($signed(t_i[0*TorqueW +: TorqueW])) + SumW'($signed(t_i[1*TorqueW +: TorqueW])))
             + (SumW'($signed(t_i[2*TorqueW +: TorqueW])) + SumW'($signed(t_i[3*TorqueW +: TorqueW])));
  assign res = (ResW'($signed(ttc_i)) <<< (ResF - TotalF)) - (ResW'(sum) <<< (ResF - TorqueF));
  tva_fx_quant #(.InW(ResW), .InF(ResF), .InS(1'b1), .OutW(RW), .OutF(RF), .OutS(1'b1),
                   .Round(0), .Sat(1'b0)) u_q_r (.a_i(res), .y_o(r));
  logic r_pos, r_neg;
  assign r_neg = r[RW-1];
  assign r_pos = !r[RW-1] && (r != '0);

  // ---- free wheels and their count
  logic [Wheels-1:0] free;
  logic [CntW-1:0] n;
  for (genvar i = 0; i < Wheels; i++) begin : g_free
    logic signed [TorqueW-1:0] ti;
    assign ti = $signed(t_i[i*TorqueW +: TorqueW]);
    assign free[i] = (r_pos && (ti < $signed(tva_cfg_pkg::TeMaxRaw)))
                  || (r_neg && (ti > -$signed(tva_cfg_pkg::TeMaxRaw)));
  end
  always_comb begin
    n = '0;
    for (int i = 0; i < Wheels; i++) n = n + CntW'(free[i]);
  end

  // ---- delta = r (1/n) toward zero; first = r - delta (n - 1)
  logic [NW-1:0] recip;
  always_comb begin
    unique case (n)
      CntW'(1): recip = tva_cfg_pkg::RecipN1Raw;
      CntW'(2): recip = tva_cfg_pkg::RecipN2Raw;
      CntW'(3): recip = tva_cfg_pkg::RecipN3Raw;
      CntW'(4): recip = tva_cfg_pkg::RecipN4Raw;
      default:  recip = '0;  // n = 0: no free wheel, delta = 0
    endcase
  end
  logic signed [PW-1:0] prod;
  logic [DW-1:0] delta;
  // r (1/n): 18 b unsigned by 22 b signed on one 18x18 multiplier and shifted adds
  // (tva_mul_limbs), exact
  logic [PW-2:0] prod_y;
  tva_mul_limbs #(.AW(NW), .AS(1'b0), .BW(RW), .BS(1'b1), .SmallW(MulSmallW))
    u_mul_r (.a_i(recip), .b_i(r), .y_o(prod_y));
  assign prod = PW'($signed(prod_y));
  tva_fx_quant #(.InW(PW), .InF(PF), .InS(1'b1), .OutW(DW), .OutF(DF), .OutS(1'b1),
                   .Round(2), .Sat(1'b1)) u_q_delta (.a_i(prod), .y_o(delta));
  logic [CntW-1:0] nm1;
  logic signed [MW-1:0] dn;
  logic signed [FiW-1:0] fi;
  logic [RW-1:0] first, delta_r;
  assign nm1 = (n != '0) ? n - CntW'(1) : '0;
  // delta (n - 1) by shift-add over the bits of n - 1 (n - 1 <= Wheels - 1: no multiplier)
  always_comb begin
    dn = '0;
    for (int b = 0; b < CntW; b++) begin
      if (nm1[b]) dn = dn + (MW'($signed(delta)) <<< b);
    end
  end
  assign fi = (FiW'($signed(r)) <<< (FiF - RF)) - (FiW'(dn) <<< (FiF - MF));
  tva_fx_quant #(.InW(FiW), .InF(FiF), .InS(1'b1), .OutW(RW), .OutF(RF), .OutS(1'b1),
                   .Round(0), .Sat(1'b0)) u_q_first (.a_i(fi), .y_o(first));
  tva_fx_quant #(.InW(DW), .InF(DF), .InS(1'b1), .OutW(RW), .OutF(RF), .OutS(1'b1),
                   .Round(0), .Sat(1'b0)) u_q_delta_r (.a_i(delta), .y_o(delta_r));

  // ---- move the free wheels
  logic signed [CW-1:0] te_a, nte_a;
  assign te_a = CW'($signed(tva_cfg_pkg::TeMaxRaw)) <<< (CF - TorqueF);
  assign nte_a = -te_a;
  for (genvar i = 0; i < Wheels; i++) begin : g_move
    logic seen;  // a free wheel before this one took `first`
    logic [RW-1:0] share;
    logic signed [StW-1:0] nt;
    logic signed [CW-1:0] nt_a;
    logic [TorqueW-1:0] nt_t, t_new;
    if (i == 0) begin : g_first
      assign seen = 1'b0;
    end else begin : g_later
      assign seen = |free[i-1:0];
    end
    assign share = seen ? delta_r : first;
    assign nt = (StW'($signed(t_i[i*TorqueW +: TorqueW])) <<< (StF - TorqueF))
              + (StW'($signed(share)) <<< (StF - RF));
    assign nt_a = CW'(nt) <<< (CF - StF);
    tva_fx_quant #(.InW(StW), .InF(StF), .InS(1'b1), .OutW(TorqueW), .OutF(TorqueF),
                     .OutS(1'b1), .Round(1), .Sat(1'b1)) u_q_nt (.a_i(nt), .y_o(nt_t));
    always_comb begin
      if (!free[i]) begin
        t_new = t_i[i*TorqueW +: TorqueW];
      end else if (nt_a > te_a) begin
        t_new = tva_cfg_pkg::TeMaxRaw;
      end else if (nt_a < nte_a) begin
        t_new = TorqueW'(-$signed(tva_cfg_pkg::TeMaxRaw));
      end else begin
        t_new = nt_t;
      end
    end
    assign t_o[i*TorqueW +: TorqueW] = t_new;
  end
endmodule

`default_nettype wire
