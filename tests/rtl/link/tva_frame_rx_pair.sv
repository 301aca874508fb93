// tva_frame_rx_pair.sv - bench top: two tva_frame_rx on one byte stream, one at the request's
// payload size (the board's decoder, the default parameter) and one at the response's (a
// host-side decoder in RTL, and a second parameter value), so that one Verilated model checks
// both configurations against their cycle models (test_frame_rx_pair.cpp). Not used on the board.
`default_nettype none

module tva_frame_rx_pair (
  input  logic                                             clk_i,
  input  logic                                             rst_ni,
  input  logic                                             byte_valid_i,
  input  logic [7:0]                                       byte_i,
  input  logic                                             flush_i,
  output logic                                             req_frame_valid_o,
  output logic [7:0]                                       req_seq_o,
  output logic [tva_cfg_pkg::LinkRequestPayloadBytes*8-1:0]  req_payload_o,
  output logic                                             req_bad_o,
  output logic [15:0]                                      req_bad_count_o,
  output logic                                             rsp_frame_valid_o,
  output logic [7:0]                                       rsp_seq_o,
  output logic [tva_cfg_pkg::LinkResponsePayloadBytes*8-1:0] rsp_payload_o,
  output logic                                             rsp_bad_o,
  output logic [15:0]                                      rsp_bad_count_o
);

  tva_frame_rx #(.PayloadBytes(tva_cfg_pkg::LinkRequestPayloadBytes)) u_req (
    .clk_i,
    .rst_ni,
    .byte_valid_i,
    .byte_i,
    .flush_i,
    .frame_valid_o(req_frame_valid_o),
    .seq_o        (req_seq_o),
    .payload_o    (req_payload_o),
    .bad_o        (req_bad_o),
    .bad_count_o  (req_bad_count_o)
  );

  tva_frame_rx #(.PayloadBytes(tva_cfg_pkg::LinkResponsePayloadBytes)) u_rsp (
    .clk_i,
    .rst_ni,
    .byte_valid_i,
    .byte_i,
    .flush_i,
    .frame_valid_o(rsp_frame_valid_o),
    .seq_o        (rsp_seq_o),
    .payload_o    (rsp_payload_o),
    .bad_o        (rsp_bad_o),
    .bad_count_o  (rsp_bad_count_o)
  );

endmodule

`default_nettype wire
