// tva_uart_tx.sv - the link UART's transmitter, 8N1 (start bit, eight data bits LSB first, stop
// bit), clocks per bit set at run time. RTL of hls/uart/uart_tx.hpp UartTx, equal to it at every
// output after every clock edge (tests/rtl/uart); README.md has the timing in words.
//
//   clks_per_bit_i  T, held constant (change only in reset or while idle), >= UartMinClocksPerBit
//   valid_i/data_i  a byte offered; taken at an edge with valid_i && ready_o
//   ready_o         high while idle and during the last cycle of the stop bit (a function of
//                   registers only: no path from valid_i)
//   tx_o            the line, straight from a register (idle high)
//
// Timing: the edge that takes a byte (edge E) loads the start bit into tx_q, so tx_o is low
// after edge E; bit b (0 start, 1..8 data LSB first, 9 stop) is on tx_o after edges
// E + b T .. E + (b + 1) T - 1, exactly T cycles each. ready_o is high after edge E + 10 T - 1, so
// with valid_i held the next byte is taken at edge E + 10 T and its start bit follows the stop
// bit with no gap. Without a byte tx_o stays high and ready_o stays high.
//
// cnt_q counts the cycles left in the current bit (T - 1 down to 0); shift_q holds the data bits
// still to send, LSB next, with 1s entering from the top, so that after the eighth shift its
// LSB is the stop bit. Reset (rst_ni low, asynchronous): tx_o high, idle, ready.
`default_nettype none

module tva_uart_tx (
  input  logic                                      clk_i,
  input  logic                                      rst_ni,
  input  logic [tva_cfg_pkg::UartClocksPerBitW-1:0] clks_per_bit_i,
  input  logic                                      valid_i,
  input  logic [7:0]                                data_i,
  output logic                                      ready_o,
  output logic                                      tx_o
);

  localparam int CntW     = tva_cfg_pkg::UartClocksPerBitW;
  localparam int CharBits = tva_cfg_pkg::UartBitsPerChar;  // start + 8 data + stop
  localparam int StopBit  = CharBits - 1;                  // bit index of the stop bit
  localparam int DataBits = $bits(data_i);
  localparam int BitW     = 4;                             // bit index 0 .. StopBit

  logic                busy_q, busy_d;
  logic [CntW-1:0]     cnt_q, cnt_d;
  logic [BitW-1:0]     bit_q, bit_d;
  logic [DataBits-1:0] shift_q, shift_d;
  logic                tx_q, tx_d;
  logic                ready;
  logic [CntW-1:0]     reload;

  assign ready  = !busy_q || (bit_q == BitW'(StopBit) && cnt_q == '0);
  assign reload = clks_per_bit_i - CntW'(1);

  always_comb begin
    busy_d  = busy_q;
    cnt_d   = cnt_q;
    bit_d   = bit_q;
    shift_d = shift_q;
    tx_d    = tx_q;
    if (valid_i && ready) begin
      busy_d  = 1'b1;
      bit_d   = '0;
      cnt_d   = reload;
      shift_d = data_i;
      tx_d    = 1'b0;  // start bit
    end else if (busy_q) begin
      if (cnt_q != '0) begin
        cnt_d = cnt_q - CntW'(1);
      end else if (bit_q == BitW'(StopBit)) begin
        busy_d = 1'b0;  // the stop bit (1) stays on the line
      end else begin
        bit_d   = bit_q + BitW'(1);
        cnt_d   = reload;
        tx_d    = shift_q[0];
        shift_d = {1'b1, shift_q[DataBits-1:1]};
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q  <= 1'b0;
      cnt_q   <= '0;
      bit_q   <= '0;
      shift_q <= '0;
      tx_q    <= 1'b1;
    end else begin
      busy_q  <= busy_d;
      cnt_q   <= cnt_d;
      bit_q   <= bit_d;
      shift_q <= shift_d;
      tx_q    <= tx_d;
    end
  end

  assign ready_o = ready;
  assign tx_o    = tx_q;

`ifdef FORMAL
  // Properties (immediate assertions; rtl/uart/README.md shows how Yosys proves them).
  always_comb begin
    // The bit index never passes the stop bit.
    assert (bit_q <= BitW'(StopBit));
    // While idle the line is high (the stop bit stays on it).
    if (!busy_q) assert (tx_q);
    // During the stop bit the line is high.
    if (busy_q && bit_q == BitW'(StopBit)) assert (tx_q);
    // In bit b the top b bits of the shift register are the 1s shifted in (what makes the stop
    // bit come out high after the eighth shift).
    if (busy_q) assert ((shift_q | ({DataBits{1'b1}} >> bit_q)) == {DataBits{1'b1}});
  end
`endif

endmodule

`default_nettype wire
