# tva_board_top.sdc - TimeQuest timing constraints of the FPGA top level (rtl/board/tva_board_top.sv).
#
# One clock (clk_i, the board oscillator); every other port is either asynchronous to it and
# resynchronised inside the design (inputs) or far slower than it (outputs). The clock period
# is never typed here: it is ::tva(clock_period_ns) of the generated tva_target.tcl (from
# hls/alloc/target.hpp, link::kBoardClockHz of hls/link/protocol.hpp).
#
# DECISION, how this file finds tva_target.tcl: TimeQuest (quartus_sta, and quartus_fit for
# timing-driven fitting) reads SDC files with the project directory as its working directory.
# scripts/quartus/tva_quartus.tcl copies the generated tva_target.tcl into the project directory
# each time it creates the project, and this file sources it from [pwd] unless ::tva is already
# defined (a caller that sourced tva_target.tcl itself, e.g. the tclsh check of tests/quartus).
# Re-run the project script after the C++ configuration changes, so the copy is current.

# Load the generated target values unless a caller already did.
if {![info exists ::tva(clock_period_ns)]} {
  # The copy the project script put next to the project files.
  set tva_target_file [file join [pwd] tva_target.tcl]
  # Fail with a message that says what to do, instead of an unknown-variable error below.
  if {![file exists $tva_target_file]} {
    error "[info script]: $tva_target_file not found; create the project with scripts/quartus/tva_quartus.tcl, which copies it there"
  }
  # Defines ::tva(clock_period_ns) and the rest of the target values.
  source $tva_target_file
}

# Report times in ns with ps resolution, the unit of ::tva(clock_period_ns).
set_time_format -unit ns -decimal_places 3

# ---- clock
# The board oscillator on clk_i, the only clock of the design (no PLL: the 50 MHz of the paper
# is used directly); 50 % duty cycle is the default waveform.
create_clock -name clk_i -period $::tva(clock_period_ns) [get_ports {clk_i}]
# The design has no PLL; this derives the output clocks of any PLL a user's board design adds.
derive_pll_clocks
# Adds the device's clock jitter and PLL uncertainty to every clock-to-clock transfer.
derive_clock_uncertainty

# ---- asynchronous inputs
# uart_rx_i: the RS232 line (after the level shifter), asynchronous to clk_i. It goes through
# the two-flop synchroniser of rtl/uart/tva_uart_rx.sv (sync1_q, sync2_q, marked
# SYNCHRONIZER_IDENTIFICATION FORCED_IF_ASYNCHRONOUS) and nothing else reads it; the bit is
# sampled at mid-bit by a majority of three, so no pin-to-register delay matters.
# The input delay ties the port to clk_i so TimeQuest lists it as constrained (no unconstrained
# input port); 0 ns because the value is irrelevant once the path is false.
set_input_delay -clock [get_clocks {clk_i}] 0.000 [get_ports {uart_rx_i}]
# No timing requirement from the asynchronous line to the first synchroniser flop.
set_false_path -from [get_ports {uart_rx_i}]

# rst_ni: the push button, asserted asynchronously and released through the two-flop reset
# synchroniser of tva_board_top (rst_sync_q); it drives only the asynchronous clear of those
# two flops, whose release is re-timed to clk_i by the synchroniser itself.
# Tie the port to clk_i (constrained, see uart_rx_i); value irrelevant, the path is false.
set_input_delay -clock [get_clocks {clk_i}] 0.000 [get_ports {rst_ni}]
# A button press has no timing relation to clk_i; the internal synchronised reset (rst_n) is
# timed normally by recovery/removal checks, which this does not touch.
set_false_path -from [get_ports {rst_ni}]

# baud_sel_i[1:0]: slide or DIP switches. They ARE synchronised: two flops per bit in
# tva_board_top (sel_meta_q, sel_q), so this is an asynchronous input like uart_rx_i. The two
# bits are synchronised independently, so during a change the pair may be seen mixed for one
# clock: the switches are quasi-static (set before reset or while the line is idle, as
# rtl/uart requires for clks_per_bit_i), so this is accepted and no skew constraint is set.
# Tie the ports to clk_i (constrained); value irrelevant, the paths are false.
set_input_delay -clock [get_clocks {clk_i}] 0.000 [get_ports {baud_sel_i[*]}]
# No timing requirement from a hand-set switch to its synchroniser.
set_false_path -from [get_ports {baud_sel_i[*]}]

# ---- slow outputs
# uart_tx_o: straight from a register (tva_uart_tx tx_q); one bit lasts at least
# UartMinClocksPerBit clocks (8 clocks = 160 ns at 6.25 Mbaud), and the receiver samples at
# mid-bit, so a few ns of clock-to-pad delay are a few per cent of a bit: no output timing is
# needed. The output delay ties the port to clk_i (constrained output port); 0 ns because the
# path is false.
set_output_delay -clock [get_clocks {clk_i}] 0.000 [get_ports {uart_tx_o}]
# No timing requirement on the UART line beyond the bit time, which the RTL counts.
set_false_path -to [get_ports {uart_tx_o}]

# led_o[2:0]: LED drivers from registers, each event held for 2^BoardLedHoldBits clocks (tens
# of ms): a human looks at them. Tie the ports to clk_i (constrained); value irrelevant.
set_output_delay -clock [get_clocks {clk_i}] 0.000 [get_ports {led_o[*]}]
# No timing requirement to an LED.
set_false_path -to [get_ports {led_o[*]}]
