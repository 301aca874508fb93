// frame_rx_model.hpp - cycle-accurate model of the board's frame decoder rtl/link/tva_frame_rx.sv:
// the specification the RTL equals at every clock edge (tests/rtl/link).
//
// Clocking model (as hls/rng): one call of clock() is one rising edge; it samples the inputs and
// returns the outputs after that edge. Every output is a register, so outputs never depend on
// the inputs of the same cycle. reset() is the asynchronous reset (rst_ni = 0).
//
// Behaviour: the resynchronisation rule of frame.hpp (FrameParser), one byte per clock at most,
// with any spacing (no minimum distance between bytes, see "Rolling check"):
//   - flush: the window is cleared; a byte offered at the same edge is dropped (it belongs to the
//     broken character or break the flush reports); no pulse.
//   - byte: it enters the window (N = kHeaderBytes + P + kCrcBytes bytes, the oldest leaves when
//     full). If the window is now full, its oldest byte is kSof and its LEN byte equals P (a
//     candidate), the CRC decides at this same edge (latency 1: frame_valid / bad are high after
//     the edge that sampled the window's last byte):
//       match    -> frame_valid = 1, seq and payload loaded from the window (held until the next
//                   accepted frame), the window cleared;
//       mismatch -> bad = 1, bad_count + 1 (saturating at 0xFFFF), the window keeps sliding.
//   - otherwise frame_valid = bad = 0.
// Reset clears the window, the pulses and bad_count; seq and payload are datapath registers and
// keep their value (rtl/README.md reset policy; 0 at power-up in simulation).
//
// Rolling check (what the RTL implements, modelled register for register). The CRC span is the
// window without its SOF byte: L = N - 1 bytes (SEQ .. CRC low). Only the span is stored: with
// the incoming byte it forms the window to check, whose oldest byte leaves at that edge. rem
// holds the init-0 CRC of the span's bytes received since the last clear (missing bytes count as
// zeros, which do not change an init-0 CRC); each byte updates it in one step,
//   rem' = crc16_step(rem, b) ^ (span was full ? crc16_drop(leaving byte, L) : 0),
// and the window's CRC is zero exactly when rem' equals the init term crc16_zeros(init, L)
// (crc16.hpp). So the decision never re-reads the window and takes no extra clocks; FrameParser
// computes the same CRC directly from the window, and tests/hls_link checks the two agree.
//
// `crc_init` exists for the benches only: a model built with another init value is a
// deliberately wrong specification, which the RTL bench must catch.
#ifndef TVA_HLS_LINK_FRAME_RX_MODEL_HPP
#define TVA_HLS_LINK_FRAME_RX_MODEL_HPP

#include <array>
#include <cstdint>

#include "link/crc16.hpp"
#include "link/protocol.hpp"

namespace tva::hls::link {

struct FrameRxIn {
  bool byte_valid = false;
  std::uint8_t byte = 0;
  bool flush = false;
};

template <int P>
struct FrameRxOutT {
  bool frame_valid = false;
  std::uint8_t seq = 0;
  std::array<std::uint8_t, P> payload{};  // payload byte k = RTL payload_o[8k +: 8]
  bool bad = false;
  std::uint16_t bad_count = 0;
};

template <int P>
class FrameRxModelT {
 public:
  static_assert(P >= 1 && P <= 255, "LEN is one byte");
  static constexpr int kPayloadBytes = P;
  static constexpr int kWindowBytes = kHeaderBytes + P + kCrcBytes;
  static constexpr int kSpanBytes = kWindowBytes - 1;  // SEQ .. CRC low
  using Out = FrameRxOutT<P>;

  explicit FrameRxModelT(std::uint16_t crc_init = kCrcInit)
      : residue_(crc16_zeros(crc_init, kSpanBytes)) {}

  // Asynchronous reset: control state only (window fill, remainder, pulses, bad_count).
  void reset() {
    fill_ = 0;
    rem_ = 0;
    out_.frame_valid = false;
    out_.bad = false;
    out_.bad_count = 0;
  }

  // One rising edge.
  const Out& clock(const FrameRxIn& in) {
    out_.frame_valid = false;
    out_.bad = false;
    if (in.flush) {
      fill_ = 0;
      rem_ = 0;
      return out_;
    }
    if (!in.byte_valid) return out_;
    // The window to check is the stored span and the incoming byte; its oldest byte (span_[0],
    // the SOF position) leaves the span, which matters only if the span was full.
    const bool full = fill_ == kSpanBytes;
    std::array<std::uint8_t, kWindowBytes> w;
    for (int k = 0; k < kSpanBytes; ++k) w[k] = span_[k];
    w[kWindowBytes - 1] = in.byte;
    std::uint16_t rem = crc16_step(rem_, in.byte);
    if (full) rem = static_cast<std::uint16_t>(rem ^ drop(span_[0]));
    for (int k = 0; k < kSpanBytes; ++k) span_[k] = w[k + 1];
    rem_ = rem;
    if (!full) ++fill_;
    if (!full || w[kSofIndex] != kSof || w[kLenIndex] != P) return out_;
    if (rem_ == residue_) {
      out_.frame_valid = true;
      out_.seq = w[kSeqIndex];
      for (int k = 0; k < P; ++k) out_.payload[k] = w[kHeaderBytes + k];
      fill_ = 0;
      rem_ = 0;
    } else {
      out_.bad = true;
      if (out_.bad_count != 0xFFFFu) ++out_.bad_count;
    }
    return out_;
  }

  const Out& out() const { return out_; }
  int fill() const { return fill_; }  // valid span bytes
  const std::array<std::uint8_t, kSpanBytes>& span() const { return span_; }
  std::uint16_t remainder() const { return rem_; }

 private:
  // crc16_drop(a, L) as the XOR of the 8 constant rows of a's set bits (the RTL's form).
  static constexpr std::array<std::uint16_t, 8> make_rows() {
    std::array<std::uint16_t, 8> r{};
    for (int i = 0; i < 8; ++i) r[i] = crc16_drop_row(i, kSpanBytes);
    return r;
  }
  static constexpr std::array<std::uint16_t, 8> kDropRows = make_rows();
  static constexpr std::uint16_t drop(std::uint8_t a) {
    std::uint16_t d = 0;
    for (int i = 0; i < 8; ++i) {
      if ((a >> i) & 1u) d = static_cast<std::uint16_t>(d ^ kDropRows[i]);
    }
    return d;
  }

  std::uint16_t residue_;
  std::array<std::uint8_t, kSpanBytes> span_{};  // the last kSpanBytes bytes, [0] oldest
  int fill_ = 0;                                 // valid bytes in span_ (0 .. kSpanBytes)
  std::uint16_t rem_ = 0;
  Out out_{};
};

using FrameRxModel = FrameRxModelT<kRequestPayloadBytes>;          // the board's request decoder
using FrameRxResponseModel = FrameRxModelT<kResponsePayloadBytes>;  // same decoder, response size

}  // namespace tva::hls::link

#endif  // TVA_HLS_LINK_FRAME_RX_MODEL_HPP
