// tva_ram_1w1r.sv - simple dual-port memory: one write port, one registered read port with a
// read enable, no reset (rtl/README.md: memories are not reset). The form block-RAM inference
// expects (Quartus altsyncram / M9K "simple dual port", Yosys memory_bram): the read register
// keeps its word while re_i is 0. A read and a write of the same address at one edge return the
// OLD word; the swarm's schedule never does both (tva_swarm.sv).
//
//   tva_ram_1w1r #(.Width(W), .Depth(N)) u_mem (.clk_i, .we_i, .waddr_i, .wdata_i, .re_i,
//                                              .raddr_i, .rdata_o);
//   read: raddr_i with re_i before edge k -> rdata_o after edge k (latency 1, as a BRAM).
`default_nettype none

module tva_ram_1w1r #(
  parameter int Width = 1,
  parameter int Depth = 2,
  localparam int AddrW = $clog2(Depth)
) (
  input  logic             clk_i,
  input  logic             we_i,
  input  logic [AddrW-1:0] waddr_i,
  input  logic [Width-1:0] wdata_i,
  input  logic             re_i,
  input  logic [AddrW-1:0] raddr_i,
  output logic [Width-1:0] rdata_o
);
  logic [Width-1:0] mem_q [Depth];
  logic [Width-1:0] rdata_q;

  always_ff @(posedge clk_i) begin
    if (we_i) mem_q[waddr_i] <= wdata_i;
  end

  always_ff @(posedge clk_i) begin
    if (re_i) rdata_q <= mem_q[raddr_i];
  end

  assign rdata_o = rdata_q;
endmodule

`default_nettype wire
