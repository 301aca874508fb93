// tva_board_top.sv - the FPGA board: serial requests in, torque commands out (README.md).
//
// Data flow: uart_rx_i -> tva_uart_rx (bytes) -> two tva_frame_rx on the same bytes (request
// frames of 25 and of 34 payload bytes, CRC checked; the long one carries t_prev) -> request
// unpacking (wire fields sign- or zero-extended; t_prev from a long request, else the board's own
// previous command) -> tva_pso_mpc (one solve) -> response payload -> tva_frame_tx -> tva_uart_tx ->
// uart_tx_o. The protocol is hls/link/protocol.hpp; every width and constant here comes from the
// generated package tva_cfg_pkg.
//
// Response timing: SOF, SEQ and LEN go out as soon as a request is accepted, STATUS as soon as
// the allocator's set-up has it (status_valid_o), all while the allocator solves; the torques
// and the CRC follow the solve.
// Busy rule: a request frame that completes while a solve or its response is in progress is
// answered with a refusal (reply code LinkReplyRefused, torques 0) after the current response;
// refusals wait in arrival order in a queue of tva_cfg_pkg::BoardRefusalDepth sequence numbers,
// sized for request frames back to back at the fastest baud setting (rtl/gen/emit_link.cpp); a
// frame that finds the queue full is never answered and lights the error LED (README.md).
// Clear: a break on the line (held low for longer than a character) clears the allocator (the
// random lanes and warm start, PsoMpcT::reset()) and the board's previous command, as a reset
// does; the host sends one before a run.
// Reset: rst_ni (push button, active low) is asserted asynchronously and released synchronously.
// No vendor primitives.
`default_nettype none

module tva_board_top (
  input  logic       clk_i,       // 50 MHz board clock
  input  logic       rst_ni,      // push button, active low, asynchronous
  input  logic [1:0] baud_sel_i,  // switches: 0 = 115,200, 1 = 921,600, 2 = 3,000,000, 3 = 6,250,000
  input  logic       uart_rx_i,   // RS232 receive (after the level shifter), idle high
  output logic       uart_tx_o,   // RS232 transmit, idle high
  output logic [2:0] led_o        // 0 link alive, 1 frame error, 2 solve busy (held 2^22 clocks)
);
  localparam int W = tva_cfg_pkg::Wheels;
  localparam int ReqBytes = tva_cfg_pkg::LinkRequestPayloadBytes;
  localparam int LongBytes = tva_cfg_pkg::LinkRequestTprevPayloadBytes;
  localparam int RespBytes = tva_cfg_pkg::LinkResponsePayloadBytes;
  localparam int KW = tva_cfg_pkg::LinkKappaBits;
  localparam int FW = tva_cfg_pkg::LinkFzBits;
  localparam int MW = tva_cfg_pkg::LinkMuBits;
  localparam int VW = tva_cfg_pkg::LinkSpeedBits;
  localparam int ZW = tva_cfg_pkg::LinkMzRefBits;
  localparam int TW = tva_cfg_pkg::LinkTotalBits;
  localparam int TqW = tva_cfg_pkg::TorqueW;
  localparam int CpbW = tva_cfg_pkg::UartClocksPerBitW;
  // Bit offsets of the request fields in the payload (protocol.hpp order).
  localparam int OffFz = W * KW;
  localparam int OffMu = OffFz + W * FW;
  localparam int OffV = OffMu + MW;
  localparam int OffMz = OffV + VW;
  localparam int OffTt = OffMz + ZW;
  localparam int ReqBitsUsed = OffTt + TW;

  // ---- reset: asynchronous assert, synchronous release
  logic [1:0] rst_sync_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) rst_sync_q <= 2'b00;
    else         rst_sync_q <= {rst_sync_q[0], 1'b1};
  end
  logic rst_n;
  assign rst_n = rst_sync_q[1];

  // ---- baud switch (asynchronous input: two flops)
  logic [1:0] sel_meta_q, sel_q;
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      sel_meta_q <= 2'b00;
      sel_q <= 2'b00;
    end else begin
      sel_meta_q <= baud_sel_i;
      sel_q <= sel_meta_q;
    end
  end
  logic [CpbW-1:0] clks_per_bit;
  always_comb begin
    unique case (sel_q)
      2'd0:    clks_per_bit = CpbW'(tva_cfg_pkg::UartClocksPerBitSlow);
      2'd1:    clks_per_bit = CpbW'(tva_cfg_pkg::UartClocksPerBitFast);
      2'd2:    clks_per_bit = CpbW'(tva_cfg_pkg::UartClocksPerBitBringUp);
      default: clks_per_bit = CpbW'(tva_cfg_pkg::UartClocksPerBitMin);
    endcase
  end

  // ---- receive: bytes, then frames
  logic       rx_valid, rx_frame_err, rx_break, rx_idle_unused;
  logic [7:0] rx_data;
  tva_uart_rx u_uart_rx (
    .clk_i, .rst_ni (rst_n),
    .clks_per_bit_i (clks_per_bit),
    .rx_i        (uart_rx_i),
    .valid_o     (rx_valid),
    .data_o      (rx_data),
    .frame_err_o (rx_frame_err),
    .break_o     (rx_break),
    .idle_o      (rx_idle_unused)
  );

  logic                   short_frame, short_bad, long_frame, long_bad;
  logic [7:0]             short_seq, long_seq;
  logic [ReqBytes*8-1:0]  short_payload;
  logic [LongBytes*8-1:0] long_payload;
  logic [15:0]            short_bad_count_unused, long_bad_count_unused;
  tva_frame_rx #(.PayloadBytes(ReqBytes)) u_frame_rx (
    .clk_i, .rst_ni (rst_n),
    .byte_valid_i  (rx_valid),
    .byte_i        (rx_data),
    .flush_i       (rx_frame_err | rx_break),
    .frame_valid_o (short_frame),
    .seq_o         (short_seq),
    .payload_o     (short_payload),
    .bad_o         (short_bad),
    .bad_count_o   (short_bad_count_unused)
  );
  tva_frame_rx #(.PayloadBytes(LongBytes)) u_frame_rx_long (
    .clk_i, .rst_ni (rst_n),
    .byte_valid_i  (rx_valid),
    .byte_i        (rx_data),
    .flush_i       (rx_frame_err | rx_break),
    .frame_valid_o (long_frame),
    .seq_o         (long_seq),
    .payload_o     (long_payload),
    .bad_o         (long_bad),
    .bad_count_o   (long_bad_count_unused)
  );
  // One request per edge: the long form wins the (CRC-improbable) edge where both complete; the
  // short one is then refused like any request that cannot be taken.
  logic                  req_frame, bad_frame, req_long, both_frames;
  logic [7:0]            req_seq;
  logic [ReqBytes*8-1:0] req_payload;
  assign req_frame = short_frame || long_frame;
  assign req_long = long_frame;
  assign both_frames = short_frame && long_frame;
  assign req_seq = long_frame ? long_seq : short_seq;
  assign req_payload = long_frame ? long_payload[ReqBytes*8-1:0] : short_payload;
  assign bad_frame = short_bad || long_bad;

  // Break: rising edge of the break level clears the allocator.
  logic break_q;
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) break_q <= 1'b0;
    else        break_q <= rx_break;
  end
  logic clear;
  assign clear = rx_break && !break_q;

  // ---- request unpacking (wire -> allocator ports)
  logic [W*tva_cfg_pkg::KappaW-1:0]  kappa;
  logic [W*tva_cfg_pkg::FzW-1:0]     fz;
  logic [tva_cfg_pkg::MuW-1:0]       mu;
  logic [tva_cfg_pkg::SpeedW-1:0]    v;
  logic [tva_cfg_pkg::MzRefW-1:0]    mzref;
  logic [tva_cfg_pkg::TotalW-1:0]    tt;
  // Sign extension by replication of the wire field's top bit (each request type is wider than
  // its wire field, except Tt, which travels whole: checked below).
  always_comb begin
    for (int i = 0; i < W; i++) begin
      kappa[i*tva_cfg_pkg::KappaW +: tva_cfg_pkg::KappaW] =
          {{(tva_cfg_pkg::KappaW-KW){req_payload[i*KW + KW-1]}}, req_payload[i*KW +: KW]};
      fz[i*tva_cfg_pkg::FzW +: tva_cfg_pkg::FzW] =
          {{(tva_cfg_pkg::FzW-FW){1'b0}}, req_payload[OffFz + i*FW +: FW]};
    end
    mu = {{(tva_cfg_pkg::MuW-MW){1'b0}}, req_payload[OffMu +: MW]};
    v = {{(tva_cfg_pkg::SpeedW-VW){1'b0}}, req_payload[OffV +: VW]};
    mzref = {{(tva_cfg_pkg::MzRefW-ZW){req_payload[OffMz + ZW-1]}}, req_payload[OffMz +: ZW]};
    tt = req_payload[OffTt +: TW];
  end
  if (TW != tva_cfg_pkg::TotalW || KW >= tva_cfg_pkg::KappaW || FW >= tva_cfg_pkg::FzW ||
      MW >= tva_cfg_pkg::MuW || VW >= tva_cfg_pkg::SpeedW || ZW >= tva_cfg_pkg::MzRefW) begin : g_bad_widths
    $error("tva_board_top: wire field widths do not fit the request types");
  end
  logic unused_payload;
  assign unused_payload = ^req_payload[ReqBytes*8-1:ReqBitsUsed];
  if (LongBytes * 8 != ReqBytes * 8 + W * TqW) begin : g_bad_long
    $error("tva_board_top: the long request is the short payload plus t_prev, nothing else");
  end
  // t_prev of a long request (TorqueT raw patterns, wheel i at bits i*TorqueW)
  logic [W*TqW-1:0] long_tprev;
  assign long_tprev = long_payload[ReqBytes*8 +: W*TqW];

  // ---- the allocator
  logic                 alloc_valid, alloc_ready, alloc_done, alloc_busy, alloc_status_valid;
  logic [W*TqW-1:0]     alloc_tc, tprev_q, tprev_in;
  logic [tva_cfg_pkg::StatusW-1:0] alloc_status;
  logic                 iter_valid_unused;
  logic [$clog2(tva_cfg_pkg::Particles)-1:0] iter_gbest_unused;
  logic [tva_cfg_pkg::CostW-1:0] iter_cost_unused;
  tva_pso_mpc u_alloc (
    .clk_i, .rst_ni (rst_n),
    .clear_i      (clear),
    .req_valid_i  (alloc_valid),
    .req_ready_o  (alloc_ready),
    .kappa_i      (kappa),
    .fz_i         (fz),
    .mu_i         (mu),
    .v_i          (v),
    .mzref_i      (mzref),
    .tt_i         (tt),
    .tprev_i      (tprev_in),
    .resp_valid_o (alloc_done),
    .tc_o         (alloc_tc),
    .status_o     (alloc_status),
    .status_valid_o (alloc_status_valid),
    .busy_o       (alloc_busy),
    .iter_valid_o (iter_valid_unused),
    .iter_gbest_o (iter_gbest_unused),
    .iter_cost_o  (iter_cost_unused)
  );

  // ---- control: accept, refuse, respond
  // resp_active_q: a response frame is being sent (from its start to the encoder's idle again).
  // solving_q: the allocator runs for the accepted request. refuse_n_q refusals wait, the oldest
  // at refuse_seq_q[0 +: 8].
  localparam int RefD = tva_cfg_pkg::BoardRefusalDepth;
  localparam int RefCntW = $clog2(RefD + 1);
  logic       resp_active_q, solving_q, refuse_waiting;
  logic [RefCntW-1:0] refuse_n_q, refuse_n_d;
  logic [RefD*8-1:0]  refuse_seq_q, refuse_seq_d;
  logic       refuse_push;
  logic [7:0] refuse_push_seq;
  logic       enc_ready, enc_start;
  logic [7:0] enc_seq;
  logic       pay_valid, pay_ready;
  logic [7:0] pay_byte;
  logic [$clog2(RespBytes+1)-1:0] pay_idx_q;
  logic [RespBytes*8-1:0] resp_q;  // payload of the response being sent
  logic       resp_full_q;         // resp_q holds the whole payload (solve done, or a refusal)
  logic       resp_status_q;       // resp_q holds the STATUS byte (the set-up is done)
  logic       accept;
  logic       refused_lost;  // a refusal that found the queue full (never answered)
  // A request is accepted only when nothing is in progress (the encoder idle and no solve).
  assign accept = req_frame && !resp_active_q && !solving_q && enc_ready && alloc_ready;
  assign alloc_valid = accept;
  assign tprev_in = (accept && req_long) ? long_tprev : tprev_q;
  // A frame that cannot be taken now waits as a refusal; where a short and a long frame complete
  // at one edge the long one is taken or refused and the short one is refused (if both are
  // refused, the short one is lost: CRC-improbable).
  assign refuse_push = (req_frame && !accept) || (both_frames && accept);
  assign refuse_push_seq = (req_frame && !accept) ? req_seq : short_seq;
  assign refuse_waiting = refuse_n_q != '0;
  // The encoder starts for an accepted request, or for the oldest waiting refusal when idle.
  logic start_refusal;
  assign start_refusal = refuse_waiting && !resp_active_q && !solving_q && enc_ready && !accept;
  assign enc_start = accept || start_refusal;
  assign enc_seq = accept ? req_seq : refuse_seq_q[0 +: 8];
  assign refused_lost = (refuse_push && refuse_n_q == RefCntW'(RefD) && !start_refusal)
                      || (both_frames && !accept);
  // The queue: pop the oldest with start_refusal, push the newest behind the others.
  always_comb begin
    refuse_seq_d = refuse_seq_q;
    refuse_n_d = refuse_n_q;
    if (start_refusal) begin
      refuse_seq_d = refuse_seq_q >> 8;
      refuse_n_d = refuse_n_q - RefCntW'(1);
    end
    if (refuse_push && refuse_n_d != RefCntW'(RefD)) begin
      refuse_seq_d[refuse_n_d*8 +: 8] = refuse_push_seq;
      refuse_n_d = refuse_n_d + RefCntW'(1);
    end
  end
  // STATUS goes as soon as the set-up has it, the torques when the solve is done.
  assign pay_valid = resp_active_q && (pay_idx_q < ($clog2(RespBytes+1))'(RespBytes))
                     && (resp_full_q || (resp_status_q && pay_idx_q == '0));
  assign pay_byte = 8'(resp_q >> {pay_idx_q, 3'b000});

  logic [7:0] status_byte_solved;
  assign status_byte_solved = 8'((tva_cfg_pkg::LinkReplySolved << tva_cfg_pkg::LinkReplyShift)) |
                              8'(alloc_status);
  logic enc_idle_again;

  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      resp_active_q <= 1'b0;
      solving_q <= 1'b0;
      refuse_n_q <= '0;
      refuse_seq_q <= '0;
      pay_idx_q <= '0;
      resp_q <= '0;
      resp_full_q <= 1'b0;
      resp_status_q <= 1'b0;
      tprev_q <= '0;
    end else begin
      if (clear) tprev_q <= '0;
      refuse_n_q <= refuse_n_d;
      refuse_seq_q <= refuse_seq_d;
      if (accept) begin
        if (req_long) tprev_q <= long_tprev;
        solving_q <= 1'b1;
        resp_active_q <= 1'b1;
        resp_full_q <= 1'b0;
        resp_status_q <= 1'b0;
        pay_idx_q <= '0;
      end else if (start_refusal) begin
        resp_active_q <= 1'b1;
        resp_full_q <= 1'b1;
        pay_idx_q <= '0;
        resp_q <= '0;
        resp_q[7:0] <= 8'((tva_cfg_pkg::LinkReplyRefused << tva_cfg_pkg::LinkReplyShift));
      end
      if (alloc_status_valid && solving_q) begin
        resp_status_q <= 1'b1;
        resp_q[7:0] <= status_byte_solved;
      end
      if (alloc_done && solving_q) begin
        solving_q <= 1'b0;
        resp_full_q <= 1'b1;
        resp_q <= {alloc_tc, status_byte_solved};
        if (!clear) tprev_q <= alloc_tc;
      end
      if (pay_valid && pay_ready) pay_idx_q <= pay_idx_q + 1'b1;
      if (enc_idle_again) resp_active_q <= 1'b0;
    end
  end

  // ---- transmit: frames, then bytes
  logic       tx_valid, tx_ready;
  logic [7:0] tx_byte;
  tva_frame_tx #(.PayloadBytes(RespBytes)) u_frame_tx (
    .clk_i, .rst_ni (rst_n),
    .start_i      (enc_start),
    .seq_i        (enc_seq),
    .ready_o      (enc_ready),
    .pay_valid_i  (pay_valid),
    .pay_i        (pay_byte),
    .pay_ready_o  (pay_ready),
    .byte_valid_o (tx_valid),
    .byte_o       (tx_byte),
    .byte_ready_i (tx_ready)
  );
  // The response is over when the encoder is idle again after its start edge and all payload
  // bytes went in (the last CRC byte handed to the UART).
  assign enc_idle_again = resp_active_q && enc_ready && !enc_start && resp_full_q &&
                          (pay_idx_q == ($clog2(RespBytes+1))'(RespBytes));

  tva_uart_tx u_uart_tx (
    .clk_i, .rst_ni (rst_n),
    .clks_per_bit_i (clks_per_bit),
    .valid_i (tx_valid),
    .data_i  (tx_byte),
    .ready_o (tx_ready),
    .tx_o    (uart_tx_o)
  );

  // ---- LEDs: each event held for 2^BoardLedHoldBits clocks
  localparam int HB = tva_cfg_pkg::BoardLedHoldBits;
  logic [HB:0] led_alive_q, led_err_q, led_busy_q;  // MSB set = counting
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      led_alive_q <= '0;
      led_err_q <= '0;
      led_busy_q <= '0;
    end else begin
      led_alive_q <= req_frame ? {1'b1, {HB{1'b0}}} :
                     (led_alive_q[HB] ? led_alive_q + 1'b1 : led_alive_q);
      led_err_q <= (bad_frame || rx_frame_err || rx_break || refused_lost) ? {1'b1, {HB{1'b0}}} :
                   (led_err_q[HB] ? led_err_q + 1'b1 : led_err_q);
      led_busy_q <= alloc_busy ? {1'b1, {HB{1'b0}}} :
                    (led_busy_q[HB] ? led_busy_q + 1'b1 : led_busy_q);
    end
  end
  assign led_o = {led_busy_q[HB], led_err_q[HB], led_alive_q[HB]};

  logic unused_ok;
  assign unused_ok = ^{rx_idle_unused, short_bad_count_unused, long_bad_count_unused, iter_valid_unused, iter_gbest_unused,
                       iter_cost_unused, unused_payload};
endmodule

`default_nettype wire
