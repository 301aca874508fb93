// tva_setup_mul.sv - exact product of two fixed-point raw patterns (the ac_fixed rule: the
// product of (AW, AS) and (BW, BS) has AW + BW bits and the sum of the fraction bits; it is
// signed when either operand is). Combinational; the caller registers or narrows it
// (tva_fx_quant).
`default_nettype none

module tva_setup_mul #(
  parameter int AW = 8,
  parameter int AS = 0,  // 1 = a_i is signed
  parameter int BW = 8,
  parameter int BS = 0   // 1 = b_i is signed
) (
  input  logic [AW-1:0]    a_i,
  input  logic [BW-1:0]    b_i,
  output logic [AW+BW-1:0] p_o
);
  localparam int PW = AW + BW;

  // Both operands as PW-bit signed values (sign- or zero-extended); the exact product fits in
  // PW bits in every signedness combination, so the PW-bit signed product is exact.
  logic signed [PW-1:0] a_x, b_x;

  if (AS != 0) begin : g_a_sext
    assign a_x = PW'(signed'(a_i));
  end else begin : g_a_zext
    assign a_x = signed'(PW'(a_i));
  end
  if (BS != 0) begin : g_b_sext
    assign b_x = PW'(signed'(b_i));
  end else begin : g_b_zext
    assign b_x = signed'(PW'(b_i));
  end

  assign p_o = a_x * b_x;
endmodule

`default_nettype wire
