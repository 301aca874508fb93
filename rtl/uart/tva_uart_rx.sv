// tva_uart_rx.sv - the link UART's receiver, 8N1 (one start bit, eight data bits LSB first, one
// stop bit), clocks per bit set at run time. RTL of hls/uart/uart_rx.hpp UartRx, equal to it at
// every output after every clock edge (tests/rtl/uart); README.md has the timing in words.
//
//   clks_per_bit_i  T, held constant (change only in reset or while idle), >= UartMinClocksPerBit
//   rx_i            the asynchronous line (idle high), through a two-flop synchroniser: the logic
//                   sees it two edges late (`line` = sync2_q)
//   valid_o         1-cycle pulse when the stop bit's vote is 1: data_o holds the byte
//   data_o          the last received byte, held until the next valid_o
//   frame_err_o     1-cycle pulse instead of valid_o when the stop bit's vote is 0; the receiver
//                   then waits for the line high before it hunts for a start bit again
//   break_o         level: the line has been low for UartBitsPerChar + 1 bit times (longer than a
//                   character); falls when the line is seen high again. During a break the
//                   receiver waits for the line high: no byte and no further error.
//   idle_o          level: the line has been high for UartBitsPerChar bit times
//
// Bit timing. Edge L = the first edge that samples the start bit's low on rx_i. The state machine
// sees the low at edge L + 2 and counts cycle 0 of the start bit there (cnt_q = j at edge
// L + 2 + j within a bit). Each bit is voted from three samples at cycles mid - d, mid, mid + d
// (mid = T / 2, d = T / 8, rounded down): the first two are stored in v0_q / v1_q, the third is
// the line itself when the vote is taken. The start bit's vote must be 0, else back to hunting
// (false start: a glitch shorter than T / 2 cycles never gets past it). The stop bit is decided
// as soon as its majority is known: at its middle sample when the first two samples agree
// (always on a clean line), else at the third. valid_o (vote 1) or frame_err_o (vote 0) is high
// after edge L + 2 + 9 T + T/2 on a clean line (+ T/8 when the stop bit's first two samples
// disagree), and the receiver hunts again from the middle of the stop bit: back-to-back
// characters from a sender up to 4.8 % fast stay in step (hls/uart/README.md).
//
// Idle and break share one run-length counter of the line level: cycles within a bit time
// (run_cnt_q) and whole bit times (run_bits_q, saturating at BreakBits). It restarts at every
// change of the synchronised line, independent of the state machine.
//
// Reset (rst_ni low, asynchronous): everything, including the synchroniser (to 0: the line is
// taken as high only after it has been seen high, so a line stuck low at reset gives no byte and
// no error, only break_o after BreakBits bit times), the state (wait for the line high) and the
// output registers.
`default_nettype none

module tva_uart_rx (
  input  logic                                      clk_i,
  input  logic                                      rst_ni,
  input  logic [tva_cfg_pkg::UartClocksPerBitW-1:0] clks_per_bit_i,
  input  logic                                      rx_i,
  output logic                                      valid_o,
  output logic [7:0]                                data_o,
  output logic                                      frame_err_o,
  output logic                                      break_o,
  output logic                                      idle_o
);

  localparam int CntW     = tva_cfg_pkg::UartClocksPerBitW;
  localparam int CharBits = tva_cfg_pkg::UartBitsPerChar;  // start + 8 data + stop
  localparam int StopBit  = CharBits - 1;                  // bit index of the stop bit
  localparam int DataBits = $bits(data_o);
  // DECISION (hls/uart/uart_common.hpp kBreakBits): one bit time more than a character, so a
  // character of zeros with a low stop bit (10 bit times low) is a framing error, not a break.
  localparam int BreakBits = CharBits + 1;
  localparam int IdleBits  = CharBits;
  localparam int BitW      = 4;  // bit index 0 .. StopBit and run length 0 .. BreakBits

  typedef enum logic [1:0] {
    StWaitHigh = 2'd0,  // after reset, a framing error or a break: wait for the line high
    StHunt     = 2'd1,  // armed: the next low is a start bit
    StFrame    = 2'd2   // receiving a character
  } state_e;

  // ---- synchroniser (two flops; nothing else reads rx_i)
  (* altera_attribute = "-name SYNCHRONIZER_IDENTIFICATION FORCED_IF_ASYNCHRONOUS" *)
  logic sync1_q;
  (* altera_attribute = "-name SYNCHRONIZER_IDENTIFICATION FORCED_IF_ASYNCHRONOUS" *)
  logic sync2_q;
  logic line;
  assign line = sync2_q;

  // ---- sample points of a bit (functions of the setting only)
  logic [CntW-1:0] last_cycle, s_first, s_mid, s_last;
  assign last_cycle = clks_per_bit_i - CntW'(1);
  assign s_mid      = clks_per_bit_i >> 1;
  assign s_first    = s_mid - (clks_per_bit_i >> 3);
  assign s_last     = s_mid + (clks_per_bit_i >> 3);

  // ---- run length of the line level (idle, break)
  logic            line_q;
  logic [CntW-1:0] run_cnt_q, run_cnt_d;
  logic [BitW-1:0] run_bits_q, run_bits_d;

  always_comb begin
    run_cnt_d  = run_cnt_q;
    run_bits_d = run_bits_q;
    if (line != line_q) begin
      run_cnt_d  = CntW'(1);  // this edge is the first of the new level
      run_bits_d = '0;
    end else if (run_cnt_q == last_cycle) begin
      run_cnt_d = '0;
      if (run_bits_q != BitW'(BreakBits)) run_bits_d = run_bits_q + BitW'(1);
    end else begin
      run_cnt_d = run_cnt_q + CntW'(1);
    end
  end

  // ---- character state machine
  state_e              state_q, state_d;
  logic [CntW-1:0]     cnt_q, cnt_d;
  logic [BitW-1:0]     bit_q, bit_d;
  logic                v0_q, v0_d, v1_q, v1_d;
  logic                vote;
  logic [DataBits-1:0] shift_q, shift_d, data_q, data_d;
  logic                valid_q, valid_d, frame_err_q, frame_err_d;

  // Majority of the three samples, taken at the third; the stop bit's majority is already known
  // at its middle sample when the first two agree.
  logic stop_early, decide;
  assign stop_early = (bit_q == BitW'(StopBit)) && (cnt_q == s_mid) && (v0_q == line);
  assign decide     = (cnt_q == s_last) || stop_early;
  assign vote       = stop_early ? line : ((v0_q & v1_q) | (v0_q & line) | (v1_q & line));

  always_comb begin
    state_d     = state_q;
    cnt_d       = cnt_q;
    bit_d       = bit_q;
    v0_d        = v0_q;
    v1_d        = v1_q;
    shift_d     = shift_q;
    data_d      = data_q;
    valid_d     = 1'b0;
    frame_err_d = 1'b0;
    unique case (state_q)
      StWaitHigh: begin
        if (line) state_d = StHunt;
      end
      StHunt: begin
        if (!line) begin  // start bit: this edge is its cycle 0
          state_d = StFrame;
          cnt_d   = CntW'(1);
          bit_d   = '0;
        end
      end
      StFrame: begin
        if (cnt_q == last_cycle) begin
          cnt_d = '0;
          bit_d = bit_q + BitW'(1);
        end else begin
          cnt_d = cnt_q + CntW'(1);
        end
        if (cnt_q == s_first) v0_d = line;
        if (cnt_q == s_mid) v1_d = line;
        if (decide) begin
          if (bit_q == '0) begin
            if (vote) state_d = StHunt;  // false start
          end else if (bit_q == BitW'(StopBit)) begin
            if (vote) begin
              valid_d = 1'b1;
              data_d  = shift_q;
              state_d = StHunt;
            end else begin
              frame_err_d = 1'b1;
              state_d     = StWaitHigh;
            end
          end else begin
            shift_d = {vote, shift_q[DataBits-1:1]};
          end
        end
      end
      default: state_d = StWaitHigh;  // unused encoding
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sync1_q     <= 1'b0;
      sync2_q     <= 1'b0;
      line_q      <= 1'b0;
      run_cnt_q   <= '0;
      run_bits_q  <= '0;
      state_q     <= StWaitHigh;
      cnt_q       <= '0;
      bit_q       <= '0;
      v0_q        <= 1'b0;
      v1_q        <= 1'b0;
      shift_q     <= '0;
      data_q      <= '0;
      valid_q     <= 1'b0;
      frame_err_q <= 1'b0;
    end else begin
      sync1_q     <= rx_i;
      sync2_q     <= sync1_q;
      line_q      <= line;
      run_cnt_q   <= run_cnt_d;
      run_bits_q  <= run_bits_d;
      state_q     <= state_d;
      cnt_q       <= cnt_d;
      bit_q       <= bit_d;
      v0_q        <= v0_d;
      v1_q        <= v1_d;
      shift_q     <= shift_d;
      data_q      <= data_d;
      valid_q     <= valid_d;
      frame_err_q <= frame_err_d;
    end
  end

  assign valid_o     = valid_q;
  assign data_o      = data_q;
  assign frame_err_o = frame_err_q;
  assign break_o     = !line_q && (run_bits_q >= BitW'(BreakBits));
  assign idle_o      = line_q && (run_bits_q >= BitW'(IdleBits));

`ifdef FORMAL
  // Properties (immediate assertions; rtl/uart/README.md shows how Yosys proves them).
  always_comb begin
    // One outcome per character: a byte or an error, never both.
    assert (!(valid_o && frame_err_o));
    // Idle and break are levels of opposite line states.
    assert (!(idle_o && break_o));
    // The unused state encoding is never reached.
    assert (state_q != 2'd3);
    // The run-length counter saturates at BreakBits.
    assert (run_bits_q <= BitW'(BreakBits));
  end
`endif

endmodule

`default_nettype wire
