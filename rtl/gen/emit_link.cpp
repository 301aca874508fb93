// emit_link.cpp - section "link" of tva_cfg_pkg (see sv_emitter.hpp): the serial protocol's
// framing, field widths and UART timing from hls/link/protocol.hpp, for rtl/uart, rtl/link and
// rtl/board.
#include "alloc/cycle_model.hpp"
#include "link/protocol.hpp"
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_link(SvEmitter& e) {
  namespace l = hls::link;
  e.section("link (hls/link/protocol.hpp)");
  e.raw("LinkSof", 8, l::kSof, "start-of-frame marker");
  e.int_param("LinkHeaderBytes", l::kHeaderBytes, "SOF, SEQ, LEN");
  e.int_param("LinkCrcBytes", l::kCrcBytes, "CRC-16/CCITT-FALSE, high byte first");
  e.raw("LinkCrcPoly", 16, l::kCrcPoly);
  e.raw("LinkCrcInit", 16, l::kCrcInit);
  e.int_param("LinkKappaBits", l::kKappaField.bits, "request kappa on the wire (signed)");
  e.int_param("LinkFzBits", l::kFzField.bits, "request Fz on the wire (unsigned)");
  e.int_param("LinkMuBits", l::kMuField.bits, "request mu on the wire (unsigned)");
  e.int_param("LinkSpeedBits", l::kSpeedField.bits, "request v on the wire (unsigned)");
  e.int_param("LinkMzRefBits", l::kMzRefField.bits, "request Mz_ref on the wire (signed)");
  e.int_param("LinkTotalBits", l::kTotalField.bits, "request Tt on the wire (signed)");
  e.int_param("LinkRequestBits", l::kRequestBits);
  e.int_param("LinkRequestPayloadBytes", l::kRequestPayloadBytes);
  e.int_param("LinkRequestFrameBytes", l::kRequestFrameBytes);
  e.int_param("LinkRequestTprevPayloadBytes", l::kRequestTprevPayloadBytes, "long request: + t_prev");
  e.int_param("LinkRequestTprevFrameBytes", l::kRequestTprevFrameBytes);
  e.int_param("LinkResponsePayloadBytes", l::kResponsePayloadBytes);
  e.int_param("LinkResponseFrameBytes", l::kResponseFrameBytes);
  e.int_param("LinkReplyShift", l::kReplyShift, "STATUS bits 3:2 = reply code");
  e.int_param("LinkReplySolved", static_cast<int>(l::ReplyCode::kSolved));
  e.int_param("LinkReplyRefused", static_cast<int>(l::ReplyCode::kRefused));
  e.int_param("UartClocksPerBitW", l::kClocksPerBitWidth, "width of a clocks-per-bit setting");
  e.int_param("UartMinClocksPerBit", l::kMinClocksPerBit);
  e.int_param("UartClocksPerBitSlow", l::kClocksPerBitSlow, "115,200 baud at 50 MHz");
  e.int_param("UartClocksPerBitFast", l::kClocksPerBitFast, "921,600 baud at 50 MHz");
  e.int_param("UartClocksPerBitBringUp", l::kClocksPerBitBringUp, "3,000,000 baud at 50 MHz");
  e.int_param("UartClocksPerBitMin", l::kClocksPerBitMin, "6,250,000 baud at 50 MHz: the fewest clocks per bit");
  e.int_param("BoardLedHoldBits", l::kLedHoldBits, "LED event hold: 2^bits clocks");
  // Refusals that can wait at once (rtl/board/tva_board_top.sv): request frames back to back at
  // the fastest setting complete at most (S + R) / Q + 1 times while one solve (S clocks) and its
  // response (R) are in progress (Q: the short request frame), plus one for the edge where a
  // short and a long frame complete together. While refusals go out (R < Q) the queue shrinks.
  constexpr long long char_clocks = static_cast<long long>(l::kBitsPerChar) * l::kClocksPerBitMin;
  constexpr long long solve = hls::solve_cycles();
  constexpr long long resp = l::kResponseFrameBytes * char_clocks;
  constexpr long long req = l::kRequestFrameBytes * char_clocks;
  static_assert(resp < req, "refusals must go out faster than requests arrive");
  e.int_param("BoardRefusalDepth", (solve + resp) / req + 2, "refusals waiting at once (worst case + 1)");
  e.int_param("UartBitsPerChar", l::kBitsPerChar, "8N1: start, 8 data bits, stop");
  e.int_param("LinkSofIndex", l::kSofIndex, "header byte positions in a frame");
  e.int_param("LinkSeqIndex", l::kSeqIndex);
  e.int_param("LinkLenIndex", l::kLenIndex);
}

}  // namespace tva::rtlgen
