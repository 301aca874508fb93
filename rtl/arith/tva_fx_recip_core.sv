// tva_fx_recip_core.sv - stages 1 .. 2 + 2 RecipNewtonSteps of the reciprocal tva_fx_recip
// (fxm::recip of hls/alloc/fx_math.hpp): the normalised mantissa's reciprocal y (RecipNr) and
// {x == 0, q} for the denormalisation (tva_fx_recip_denorm), x_i an unsigned InW-bit pattern.
// One core serves inputs of several formats: an input of fewer bits, left-aligned into InW bits
// (x << (InW - its width)), gives the same q and the same y (its mantissa gains zero fraction bits
// only, which the products keep exactly and the roundings drop), so each format needs only its
// own denormalisation (tva_setup uses the same left alignment for 1/V, 1/h and 1/y on its engine).
//
// Initiation interval 1, x_i sampled at edge k shows at y_o / qz_o after edge k + RecipLatency - 2
// (RecipLatency - 1 register stages). No reset (datapath).
// Stages (registered at the end of each):
//   1      normalise: p = leading one of x, q = InW-1-p, m = x << q (m in [1, 2), InW-1 frac bits)
//   2      seed ROM (tva_fx_recip_seed_rom) at m's 6 bits below the leading one, y0 in RecipNr
//   3, 4   Newton step 1: my = m y (RecipCorr, AC_RND/AC_SAT), corr = 2 - my (clamped at 0);
//          then y = y corr (RecipNr, AC_RND/AC_SAT)
//   5, 6   Newton step 2 (tva_cfg_pkg::RecipNewtonSteps steps, two stages each)
// Multipliers per Newton step: InW x 32 (m y) and 32 x 34 (y corr); in 18x18 blocks
// 2 * (ceil(InW/18) * 2 + 2 * 2): 12 for InW = 18, 16 for InW = 24 / 28.
`default_nettype none

module tva_fx_recip_core #(
  parameter int InW = tva_cfg_pkg::YW,
  // word lengths of the result (package values; do not override)
  parameter int NrW = tva_cfg_pkg::RecipNrW,
  parameter int QzW = $clog2(InW) + 1
) (
  input  logic           clk_i,
  input  logic [InW-1:0] x_i,
  output logic [NrW-1:0] y_o,   // 1 / m, RecipNr
  output logic [QzW-1:0] qz_o   // {x == 0, q}
);

  localparam int NrF     = tva_cfg_pkg::RecipNrF;
  localparam int CoW     = tva_cfg_pkg::RecipCorrW;      // m y and 2 - m y
  localparam int CoF     = tva_cfg_pkg::RecipCorrF;
  localparam int SdW     = tva_cfg_pkg::RecipSeedW;      // seed ROM word
  localparam int SdF     = tva_cfg_pkg::RecipSeedF;
  localparam int RomBits = tva_cfg_pkg::FxRomBits;
  localparam int Steps   = tva_cfg_pkg::RecipNewtonSteps;
  localparam int QW      = QzW - 1;                      // q in [0, InW-1]
  // m y: ac_fixed<InW, 1> x ac_fixed<NrW, NrI> is exact in InW + NrW bits with (InW-1) + NrF
  // fraction bits; RecipCorr keeps CoF of them (AC_RND drops DMy bits).
  localparam int PmW     = InW + NrW;
  localparam int DMy     = (InW - 1) + NrF - CoF;
  localparam int PmRW    = PmW - DMy + 1;
  // y corr: exact in NrW + CoW bits with NrF + CoF fraction bits; RecipNr keeps NrF (drops CoF).
  localparam int PyW     = NrW + CoW;
  localparam int PyRW    = PyW - CoF + 1;

  if (3 + 2 * Steps != tva_cfg_pkg::RecipLatency) begin : g_check_latency
    $error("tva_fx_recip_core: pipeline depth differs from tva_cfg_pkg::RecipLatency");
  end
  if (DMy < 1 || InW < RomBits + 1 || NrF < SdF || NrW - NrF < SdW - SdF || NrW != tva_cfg_pkg::RecipNrW
      || QW != $clog2(InW)) begin : g_check_widths
    $error("tva_fx_recip_core: word lengths outside the range this pipeline is written for");
  end

  // ---------------------------------------------------------------- stage 1: normalise
  logic [QW-1:0]  q_d;
  logic [InW-1:0] m_d;
  always_comb begin
    q_d = '0;
    for (int k = 0; k < InW; k++) begin
      if (x_i[k]) q_d = QW'(InW - 1 - k);  // the highest set bit wins
    end
    m_d = x_i << q_d;
  end

  logic [InW-1:0] m1_q;
  logic [QzW-1:0] qz1_q;
  always_ff @(posedge clk_i) begin
    m1_q  <= m_d;
    qz1_q <= {x_i == '0, q_d};
  end

  // ---------------------------------------------------------------- stage 2: seed ROM
  logic [SdW-1:0] seed;
  tva_fx_recip_seed_rom u_seed_rom (
    .addr_i(m1_q[InW-2 -: RomBits]),
    .data_o(seed)
  );

  // Flat per-step vectors: slice s is the value entering Newton step s (s = Steps: the result).
  logic [(Steps+1)*NrW-1:0] y_s;
  logic [(Steps+1)*InW-1:0] m_s;
  logic [(Steps+1)*QzW-1:0] qz_s;

  logic [NrW-1:0] y0_q;
  logic [InW-1:0] m2_q;
  logic [QzW-1:0] qz2_q;
  always_ff @(posedge clk_i) begin
    y0_q  <= NrW'(seed) << (NrF - SdF);  // RecipSeed -> RecipNr: exact
    m2_q  <= m1_q;
    qz2_q <= qz1_q;
  end
  assign y_s[0 +: NrW]  = y0_q;
  assign m_s[0 +: InW]  = m2_q;
  assign qz_s[0 +: QzW] = qz2_q;

  // ---------------------------------------------------------------- stages 3 .. 2 + 2 Steps
  for (genvar s = 0; s < Steps; s++) begin : g_newton
    logic [NrW-1:0] y_in;
    logic [InW-1:0] m_in;
    logic [QzW-1:0] qz_in;
    assign y_in  = y_s[s*NrW +: NrW];
    assign m_in  = m_s[s*InW +: InW];
    assign qz_in = qz_s[s*QzW +: QzW];

    // stage a: my = m y (AC_RND, AC_SAT into RecipCorr), corr = 2 - my (AC_SAT: negative -> 0)
    logic [PmW-1:0]  pm;
    logic [PmRW-1:0] pm_r;
    logic [CoW-1:0]  my;
    logic [CoW-1:0]  corr_d;
    localparam logic [CoW-1:0] Two = CoW'(1) << (CoF + 1);
    // exact, unsigned: on 18x18 multipliers in limbs where one factor fits (tva_fx_mul)
    tva_fx_mul #(.AW(InW), .AS(0), .BW(NrW), .BS(0)) u_mul_my (.a_i(m_in), .b_i(y_in), .p_o(pm));
    assign pm_r = PmRW'(({1'b0, pm} + ((PmW + 1)'(1) << (DMy - 1))) >> DMy);
    assign my   = (pm_r > PmRW'({CoW{1'b1}})) ? '1 : CoW'(pm_r);
    assign corr_d = (my > Two) ? '0 : Two - my;

    logic [CoW-1:0] corr_q;
    logic [NrW-1:0] ya_q;
    logic [QzW-1:0] qza_q;
    always_ff @(posedge clk_i) begin
      corr_q <= corr_d;
      ya_q   <= y_in;
      qza_q  <= qz_in;
    end

    // stage b: y = y corr (AC_RND, AC_SAT into RecipNr)
    logic [PyW-1:0]  py;
    logic [PyRW-1:0] py_r;
    logic [NrW-1:0]  y_d;
    tva_fx_mul #(.AW(NrW), .AS(0), .BW(CoW), .BS(0)) u_mul_y (.a_i(ya_q), .b_i(corr_q), .p_o(py));
    assign py_r = PyRW'(({1'b0, py} + ((PyW + 1)'(1) << (CoF - 1))) >> CoF);
    assign y_d  = (py_r > PyRW'({NrW{1'b1}})) ? '1 : NrW'(py_r);

    logic [NrW-1:0] yb_q;
    logic [QzW-1:0] qzb_q;
    always_ff @(posedge clk_i) begin
      yb_q  <= y_d;
      qzb_q <= qza_q;
    end
    assign y_s[(s+1)*NrW +: NrW]  = yb_q;
    assign qz_s[(s+1)*QzW +: QzW] = qzb_q;

    // m is needed again by the next step only.
    if (s < Steps - 1) begin : g_m_next
      logic [InW-1:0] ma_q, mb_q;
      always_ff @(posedge clk_i) begin
        ma_q <= m_in;
        mb_q <= ma_q;
      end
      assign m_s[(s+1)*InW +: InW] = mb_q;
    end else begin : g_m_last
      assign m_s[(s+1)*InW +: InW] = '0;  // not read
    end
  end

  logic [InW-1:0] unused_m_last;
  assign unused_m_last = m_s[Steps*InW +: InW];
  assign y_o  = y_s[Steps*NrW +: NrW];
  assign qz_o = qz_s[Steps*QzW +: QzW];

endmodule

`default_nettype wire
