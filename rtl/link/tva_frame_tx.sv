// tva_frame_tx.sv - frame encoder of the serial link: payload bytes in, frame bytes out, the CRC
// computed on the fly.
//
// RTL of hls/link/frame_tx_model.hpp (FrameTxModelT<PayloadBytes>), equal at every clock edge;
// the bytes it hands over are exactly hls/link/frame.hpp encode_frame(seq, payload): SOF, SEQ,
// LEN, PAYLOAD, CRC-16/CCITT-FALSE over SEQ..PAYLOAD, high byte first (protocol.hpp).
//
// Use: wait for ready_o, pulse start_i with seq_i; SOF, SEQ and LEN go out at once, before any
// payload exists (the board starts its response while the allocator still solves). Then offer
// the PayloadBytes payload bytes in order on pay_valid_i / pay_i, taken at an edge with
// pay_valid_i && pay_ready_o (they may come late: the encoder waits); the two CRC bytes follow.
// Byte sink (tva_uart_tx): byte_valid_o / byte_o are held until an edge with byte_ready_i.
//
// Timing (rtl/README.md convention): start_i taken at edge e -> byte_valid_o with SOF after e.
// One output register: a byte is loaded only when it is empty, so a byte is handed over at most
// every second clock; with byte_ready_i always high and the payload waiting, frame byte k is
// loaded at edge e + 2k and handed over at e + 2k + 1, and ready_o returns after edge
// e + 2 (3 + PayloadBytes + 2) - 1 (edge e + 29 for the response's 15 bytes). The UART needs
// 10 bit times per byte (540 clocks at 921,600 baud), so the second clock costs nothing.
// ready_o = idle with every byte handed over; pay_ready_o = payload phase with the register empty.
// Every output is a register or a function of registers only (no input-to-output path).
// start_i while not ready_o and payload offered outside the payload phase are ignored.
//
// Reset policy (rtl/README.md): the state, the output register (valid and byte) and the payload
// counter are reset; seq_q and crc_q are loaded at start and not reset.
// Resources: the synthesis table of build/report/report.md (scripts/run.sh).
`default_nettype none

module tva_frame_tx #(
  parameter int PayloadBytes = tva_cfg_pkg::LinkResponsePayloadBytes
) (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  logic       start_i,
  input  logic [7:0] seq_i,
  output logic       ready_o,
  input  logic       pay_valid_i,
  input  logic [7:0] pay_i,
  output logic       pay_ready_o,
  output logic       byte_valid_o,
  output logic [7:0] byte_o,
  input  logic       byte_ready_i
);

  localparam int CntW = $clog2(PayloadBytes + 1);
  localparam logic [7:0] LenByte = 8'(PayloadBytes);
  localparam logic [CntW-1:0] LastPay = CntW'(PayloadBytes - 1);

  if (PayloadBytes < 1 || PayloadBytes > 255) begin : g_check_len
    $error("tva_frame_tx: PayloadBytes must fit the one-byte LEN field (1..255)");
  end

  // One byte through the CRC register, MSB first (hls/link/crc16.hpp crc16_step_bitwise).
  function automatic logic [15:0] crc_step(logic [15:0] crc, logic [7:0] b);
    logic [15:0] r;
    r = crc ^ {b, 8'h00};
    for (int k = 0; k < 8; k++) begin
      r = r[15] ? ((r << 1) ^ tva_cfg_pkg::LinkCrcPoly) : (r << 1);
    end
    crc_step = r;
  endfunction

  // The byte the output register loads next (FrameTxModelT::State, same order).
  typedef enum logic [2:0] {
    StIdle  = 3'd0,
    StSeq   = 3'd1,
    StLen   = 3'd2,
    StPay   = 3'd3,
    StCrcHi = 3'd4,
    StCrcLo = 3'd5
  } state_e;

  state_e          state_q, state_d;
  logic            valid_q, valid_d;
  logic [7:0]      byte_q, byte_d;
  logic [CntW-1:0] cnt_q, cnt_d;
  logic [7:0]      seq_q, seq_d;
  logic [15:0]     crc_q, crc_d;

  logic       load;
  logic [7:0] crc_in;   // the byte folded into the CRC this cycle
  logic [15:0] crc_next;

  assign crc_next = crc_step(crc_q, crc_in);

  always_comb begin
    state_d = state_q;
    byte_d  = byte_q;
    cnt_d   = cnt_q;
    seq_d   = seq_q;
    crc_d   = crc_q;
    crc_in  = seq_q;
    load    = 1'b0;
    unique case (state_q)
      StIdle: begin
        if (start_i && !valid_q) begin
          load    = 1'b1;
          byte_d  = tva_cfg_pkg::LinkSof;
          seq_d   = seq_i;
          crc_d   = tva_cfg_pkg::LinkCrcInit;
          state_d = StSeq;
        end
      end
      StSeq: begin
        if (!valid_q) begin
          load    = 1'b1;
          byte_d  = seq_q;
          crc_in  = seq_q;
          crc_d   = crc_next;
          state_d = StLen;
        end
      end
      StLen: begin
        if (!valid_q) begin
          load    = 1'b1;
          byte_d  = LenByte;
          crc_in  = LenByte;
          crc_d   = crc_next;
          cnt_d   = '0;
          state_d = StPay;
        end
      end
      StPay: begin
        if (!valid_q && pay_valid_i) begin
          load    = 1'b1;
          byte_d  = pay_i;
          crc_in  = pay_i;
          crc_d   = crc_next;
          cnt_d   = cnt_q + 1'b1;
          if (cnt_q == LastPay) state_d = StCrcHi;
        end
      end
      StCrcHi: begin
        if (!valid_q) begin
          load    = 1'b1;
          byte_d  = crc_q[15:8];
          state_d = StCrcLo;
        end
      end
      StCrcLo: begin
        if (!valid_q) begin
          load    = 1'b1;
          byte_d  = crc_q[7:0];
          state_d = StIdle;
        end
      end
      default: state_d = StIdle;
    endcase
    valid_d = valid_q ? !byte_ready_i : load;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      valid_q <= 1'b0;
      byte_q  <= '0;
      cnt_q   <= '0;
    end else begin
      state_q <= state_d;
      valid_q <= valid_d;
      byte_q  <= byte_d;
      cnt_q   <= cnt_d;
    end
  end

  // Loaded at start: not reset.
  always_ff @(posedge clk_i) begin
    seq_q <= seq_d;
    crc_q <= crc_d;
  end

  assign ready_o      = (state_q == StIdle) && !valid_q;
  assign pay_ready_o  = (state_q == StPay) && !valid_q;
  assign byte_valid_o = valid_q;
  assign byte_o       = byte_q;

endmodule

`default_nettype wire
