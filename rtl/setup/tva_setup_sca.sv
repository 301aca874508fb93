// tva_setup_sca.sv - SCA warm start of the set-up (hls/alloc/pso_mpc.hpp sca_allocation()), bit
// for bit: D = Mz_ref Re / (2 d) (ScaDiff), common = Tt_c / 4, room = Te_max - |common|,
// T_i = common +- min(|D|, room) (sign by wheel side and sgn D), clamped to +-Te_max.
//
// D's product Mz_ref ScaGain (exact) comes from the set-up's product engine (dd_p_i); load_i
// samples it with ttc_i (stage 1), sca_o follows one edge later (stage 2, free-running from the
// stage-1 registers, which hold until the next load_i). No reset (datapath).
`default_nettype none

// Port widths: parameters with the package's values (do not override; see tva_setup.sv).
module tva_setup_sca #(
  parameter int Wheels  = tva_cfg_pkg::Wheels,
  parameter int TotalW  = tva_cfg_pkg::TotalW,
  parameter int MzRefW  = tva_cfg_pkg::MzRefW,
  parameter int TorqueW = tva_cfg_pkg::TorqueW,
  parameter int ScaGainW = tva_cfg_pkg::ScaGainW
) (
  input  logic                      clk_i,
  input  logic                      load_i,   // sample dd_p_i and ttc_i
  input  logic [TotalW-1:0]         ttc_i,    // Tt_c (clamped)
  input  logic [MzRefW+ScaGainW-1:0] dd_p_i,  // Mz_ref [Nm] x ScaGain, exact
  output logic [Wheels*TorqueW-1:0] sca_o
);
  localparam int TorqueF = tva_cfg_pkg::TorqueF;
  localparam int DiffW = tva_cfg_pkg::ScaDiffW;
  localparam int DiffF = tva_cfg_pkg::ScaDiffF;
  localparam int DiffNW = DiffW + 1;  // -D: one more bit, exact
  localparam int ComW = tva_cfg_pkg::ScaCommonW;
  localparam int ComF = tva_cfg_pkg::ScaCommonF;
  localparam int SumW = tva_cfg_pkg::ScaSumW;
  localparam int SumF = tva_cfg_pkg::ScaSumF;
  // Package constants used in logic, as local copies (a tva_cfg_pkg:: constant in an expression
  // makes Verilator 5.006 -Wall report every unused package parameter).
  localparam logic [Wheels-1:0] RightWheels = tva_cfg_pkg::RightWheels;
  localparam logic [TorqueW-1:0] TeMax = tva_cfg_pkg::TeMaxRaw;

  // D = Mz_ref x ScaGain (dd_p_i): product rule (W and F add).
  localparam int DdPW = MzRefW + ScaGainW;
  localparam int DdPF = tva_cfg_pkg::MzRefF + tva_cfg_pkg::ScaGainF;
  // room = Te_max - |common| with ComF fraction bits (Te_max aligned up from TorqueF), exact.
  localparam int RoomW = ((TorqueW + ComF - TorqueF > ComW) ? TorqueW + ComF - TorqueF : ComW) + 1;
  // |D| compared with room at DiffF fraction bits (DiffF >= ComF), exact.
  localparam int CmpW = ((DiffW > RoomW + DiffF - ComF) ? DiffW : RoomW + DiffF - ComF) + 1;

  // ---- stage 1: D rounded into ScaDiff; common = Tt_c / 4 = Tt_c's pattern with ComF = TotalF + 2
  // fraction bits (ScaCommon is two bits wider than Total with the same integer bits).
  logic [DiffW-1:0] dd_d, dd_q;
  logic [ComW-1:0]  com_q;

  tva_fx_quant #(.InW(DdPW), .InF(DdPF), .InS(1'b1), .OutW(DiffW), .OutF(DiffF), .OutS(1'b1), .Round(1), .Sat(1'b1)) u_dd_q (
    .a_i(dd_p_i), .y_o(dd_d));

  always_ff @(posedge clk_i) begin
    if (load_i) begin
      dd_q  <= dd_d;
      com_q <= ComW'(signed'(ttc_i));
    end
  end

  // ---- stage 2: magnitude, the four torques
  logic                      neg;       // D < 0
  logic signed [DiffNW-1:0]  dd_neg;    // -D, exact
  logic [DiffW-1:0]          mag_neg;   // ScaDiff(-D) (saturates only -min)
  logic [DiffW-1:0]          mag_d;     // |D| in ScaDiff
  logic signed [ComW-1:0]    com_abs;   // |common| (in common's type, as the C++ converts -common back)
  logic signed [RoomW-1:0]   room;      // Te_max - |common| >= 0
  logic [DiffW-1:0]          room_d;    // ScaDiff(room)
  logic [DiffW-1:0]          mag;       // min(|D|, room)
  logic signed [SumW-1:0]    t_up, t_dn;  // common + mag, common - mag in ScaSum
  logic signed [SumW-1:0]    te_sum;    // Te_max aligned to ScaSum
  logic [Wheels*TorqueW-1:0] sca_d;

  assign neg = dd_q[DiffW-1];
  assign dd_neg = -(DiffNW'(signed'(dd_q)));
  tva_fx_quant #(.InW(DiffNW), .InF(0), .InS(1'b1), .OutW(DiffW), .OutF(0), .OutS(1'b1), .Round(1), .Sat(1'b1)) u_mag_neg (
    .a_i(dd_neg), .y_o(mag_neg));
  assign mag_d = neg ? mag_neg : dd_q;
  assign com_abs = signed'(com_q) < 0 ? -signed'(com_q) : signed'(com_q);
  assign room = (RoomW'(signed'(TeMax)) <<< (ComF - TorqueF)) - RoomW'(com_abs);
  tva_fx_quant #(.InW(RoomW), .InF(ComF), .InS(1'b1), .OutW(DiffW), .OutF(DiffF), .OutS(1'b1), .Round(1), .Sat(1'b1)) u_room_q (
    .a_i(room), .y_o(room_d));
  assign mag = (CmpW'(signed'(mag_d)) < (CmpW'(room) <<< (DiffF - ComF))) ? mag_d : room_d;
  assign t_up = (SumW'(signed'(com_q)) <<< (SumF - ComF)) + (SumW'(signed'(mag)) <<< (SumF - DiffF));
  assign t_dn = (SumW'(signed'(com_q)) <<< (SumF - ComF)) - (SumW'(signed'(mag)) <<< (SumF - DiffF));
  assign te_sum = SumW'(signed'(TeMax)) <<< (SumF - TorqueF);

  // The two torques common + mag and common - mag, each rounded and clamped once; each wheel
  // takes one of them (right wheels (+1) go up with D >= 0, left wheels (-1) with D < 0).
  logic [2*TorqueW-1:0] t_out;  // {down, up}
  for (genvar u = 0; u < 2; u++) begin : g_dir
    logic signed [SumW-1:0] t;
    logic [TorqueW-1:0]     t_rnd;
    assign t = (u == 0) ? t_up : t_dn;
    tva_fx_quant #(.InW(SumW), .InF(SumF), .InS(1'b1), .OutW(TorqueW), .OutF(TorqueF), .OutS(1'b1), .Round(1), .Sat(1'b1)) u_t_q (
      .a_i(t), .y_o(t_rnd));
    assign t_out[u*TorqueW +: TorqueW] = (t > te_sum) ? TeMax
                                       : ((t < -te_sum) ? TorqueW'(-signed'(TeMax)) : t_rnd);
  end
  for (genvar i = 0; i < Wheels; i++) begin : g_wheel
    assign sca_d[i*TorqueW +: TorqueW] = (RightWheels[i] != neg) ? t_out[0 +: TorqueW] : t_out[TorqueW +: TorqueW];
  end

  always_ff @(posedge clk_i) sca_o <= sca_d;
endmodule

`default_nettype wire
