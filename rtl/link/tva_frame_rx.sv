// tva_frame_rx.sv - frame decoder of the serial link: received bytes in, request frames out.
//
// RTL of hls/link/frame_rx_model.hpp (FrameRxModelT<PayloadBytes>), equal at every clock edge;
// the rule is the one of the host's FrameParser (hls/link/frame.hpp), so host and board pick up
// the same frames. Frame: SOF, SEQ, LEN, PAYLOAD, CRC-16/CCITT-FALSE over SEQ..PAYLOAD, high
// byte first (hls/link/protocol.hpp).
//
// Sliding window of the last WinBytes = LinkHeaderBytes + PayloadBytes + LinkCrcBytes bytes
// received since the last clear. When a byte fills or slides a full window whose oldest byte is
// LinkSof and whose LEN byte equals PayloadBytes (a candidate), the window's CRC decides at the
// same edge:
//   match    -> frame_valid_o pulses, seq_o / payload_o load the frame (held until the next
//               accepted frame), the window is cleared (its bytes are never reused);
//   mismatch -> bad_o pulses, bad_count_o counts (saturating), the window keeps sliding, so the
//               decoder resynchronises on the very next good frame, gap or not.
// flush_i clears the window; a byte offered at the same edge is dropped (it belongs to the broken
// character / break being reported); no pulse.
//
// Timing: latency 1 (rtl/README.md convention): frame_valid_o / bad_o are high for one cycle
// after the edge that sampled the window's last byte (the CRC low byte of a good frame). Bytes
// are taken with any spacing, down to one per clock: the whole check happens in the edge that
// takes the byte, so bytes closer than tva_uart_rx delivers them (10 * UartMinClocksPerBit clocks
// apart at least) are decoded exactly as widely spaced ones; there is no busy state, no overrun.
//
// How the CRC costs no extra clocks (rolling check, hls/link/crc16.hpp): rem_q holds the init-0
// CRC of the window's span (every byte after SOF, SpanBytes = WinBytes - 1 bytes) received since
// the last clear. A byte b updates it in one step,
//   rem_d = crc_step(rem_q, b) ^ (span full ? drop(leaving byte) : 0),
// where drop(a) = a x^(8 SpanBytes + 16) mod G is linear in a: the XOR of the DropRows entries of
// a's set bits (8 constants computed at elaboration). The window's own CRC is zero exactly when
// rem_d equals Residue = CRC of SpanBytes zero bytes from LinkCrcInit. Critical path: one byte
// step (XOR tree, 3 levels) and the drop XOR, a 16-bit compare, the clear mux.
//
// Storage: only the span (the last SpanBytes bytes) is a register; with the incoming byte it forms
// the WinBytes window that is checked, whose oldest byte (the SOF position) leaves at that edge.
// fill_q counts the valid span bytes (0 .. SpanBytes), so clearing needs no clearing of the bytes.
// Reset policy (rtl/README.md): fill_q, rem_q, the pulses and bad_count_o are reset; the span
// bytes, seq_o and payload_o are datapath and are not.
// Flip-flops at the default PayloadBytes = 25: 479 (span 232, payload 200, seq 8, rem 16,
// bad_count 16, fill 5, pulses 2); LUT6 and logic depth: the synthesis table of
// build/report/report.md (scripts/run.sh).
`default_nettype none

module tva_frame_rx #(
  parameter int PayloadBytes = tva_cfg_pkg::LinkRequestPayloadBytes
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      byte_valid_i,
  input  logic [7:0]                byte_i,
  input  logic                      flush_i,
  output logic                      frame_valid_o,
  output logic [7:0]                seq_o,
  output logic [PayloadBytes*8-1:0] payload_o,
  output logic                      bad_o,
  output logic [15:0]               bad_count_o
);

  localparam int WinBytes  = tva_cfg_pkg::LinkHeaderBytes + PayloadBytes + tva_cfg_pkg::LinkCrcBytes;
  localparam int SpanBytes = WinBytes - 1;  // SEQ .. CRC low: the CRC's own bytes included
  localparam int FillW     = $clog2(SpanBytes + 1);
  localparam int SofAt     = tva_cfg_pkg::LinkSofIndex;
  localparam int SeqAt     = tva_cfg_pkg::LinkSeqIndex;
  localparam int LenAt     = tva_cfg_pkg::LinkLenIndex;
  localparam int PayAt     = tva_cfg_pkg::LinkHeaderBytes;
  localparam logic [7:0] LenByte = 8'(PayloadBytes);
  localparam logic [FillW-1:0] SpanFull = FillW'(SpanBytes);

  if (PayloadBytes < 1 || PayloadBytes > 255) begin : g_check_len
    $error("tva_frame_rx: PayloadBytes must fit the one-byte LEN field (1..255)");
  end
  if (SofAt != 0 || SeqAt != 1) begin : g_check_layout
    $error("tva_frame_rx: the CRC span is the window without its first byte (SOF at 0, SEQ at 1)");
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

  // Register after n zero bytes (crc16_zeros).
  function automatic logic [15:0] crc_zeros(logic [15:0] crc, int n);
    logic [15:0] r;
    r = crc;
    for (int k = 0; k < n; k++) r = crc_step(r, 8'h00);
    crc_zeros = r;
  endfunction

  // Row i (bits 16i +: 16) = drop(1 << i) = init-0 CRC of byte (1 << i) and n zero bytes
  // (crc16_drop_row).
  function automatic logic [8*16-1:0] drop_rows(int n);
    logic [8*16-1:0] rows;
    rows = '0;
    for (int i = 0; i < 8; i++) rows[16*i +: 16] = crc_zeros(crc_step(16'h0000, 8'(1 << i)), n);
    drop_rows = rows;
  endfunction

  localparam logic [8*16-1:0] DropRows = drop_rows(SpanBytes);
  localparam logic [15:0]     Residue  = crc_zeros(tva_cfg_pkg::LinkCrcInit, SpanBytes);

  // Span: the last SpanBytes bytes, byte j at [8 j +: 8], j = 0 the oldest.
  logic [SpanBytes*8-1:0]    span_q, span_d;
  logic [FillW-1:0]          fill_q, fill_d;
  logic [15:0]               rem_q, rem_d;
  logic                      frame_valid_q, frame_valid_d;
  logic                      bad_q, bad_d;
  logic [15:0]               bad_count_q, bad_count_d;
  logic [7:0]                seq_q, seq_d;
  logic [PayloadBytes*8-1:0] payload_q, payload_d;

  logic [WinBytes*8-1:0] window;  // the span and the incoming byte: the window to check
  logic [15:0]           stepped;
  logic [15:0]           dropped;
  logic [7:0]            leaving;
  logic                  candidate;

  assign window  = {byte_i, span_q};
  assign leaving = span_q[7:0];  // the window's oldest byte (SOF position): leaves the span

  always_comb begin
    stepped = crc_step(rem_q, byte_i);
    dropped = '0;
    for (int i = 0; i < 8; i++) begin
      if (leaving[i]) dropped = dropped ^ DropRows[16*i +: 16];
    end
  end

  // Candidate: the window is full (the span was full), starts with SOF and carries our LEN.
  assign candidate = (fill_q == SpanFull) &&
                     (window[8*SofAt +: 8] == tva_cfg_pkg::LinkSof) &&
                     (window[8*LenAt +: 8] == LenByte);

  always_comb begin
    span_d        = span_q;
    fill_d        = fill_q;
    rem_d         = rem_q;
    frame_valid_d = 1'b0;
    bad_d         = 1'b0;
    bad_count_d   = bad_count_q;
    seq_d         = seq_q;
    payload_d     = payload_q;
    if (flush_i) begin
      fill_d = '0;
      rem_d  = '0;
    end else if (byte_valid_i) begin
      span_d = window[WinBytes*8-1:8];
      rem_d  = (fill_q == SpanFull) ? (stepped ^ dropped) : stepped;
      fill_d = (fill_q == SpanFull) ? fill_q : fill_q + 1'b1;
      if (candidate) begin
        if (rem_d == Residue) begin
          frame_valid_d = 1'b1;
          seq_d         = window[8*SeqAt +: 8];
          payload_d     = window[8*PayAt +: 8*PayloadBytes];
          fill_d        = '0;
          rem_d         = '0;
        end else begin
          bad_d = 1'b1;
          if (bad_count_q != 16'hFFFF) bad_count_d = bad_count_q + 16'd1;
        end
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fill_q        <= '0;
      rem_q         <= '0;
      frame_valid_q <= 1'b0;
      bad_q         <= 1'b0;
      bad_count_q   <= '0;
    end else begin
      fill_q        <= fill_d;
      rem_q         <= rem_d;
      frame_valid_q <= frame_valid_d;
      bad_q         <= bad_d;
      bad_count_q   <= bad_count_d;
    end
  end

  // Datapath: not reset.
  always_ff @(posedge clk_i) begin
    span_q    <= span_d;
    seq_q     <= seq_d;
    payload_q <= payload_d;
  end

  assign frame_valid_o = frame_valid_q;
  assign seq_o         = seq_q;
  assign payload_o     = payload_q;
  assign bad_o         = bad_q;
  assign bad_count_o   = bad_count_q;

endmodule

`default_nettype wire
