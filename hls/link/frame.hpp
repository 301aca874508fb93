// frame.hpp - host side of the link's framing layer (protocol.hpp): encode_frame() builds a frame,
// FrameParser finds frames in a byte stream one byte at a time.
//
// Frame: SOF, SEQ, LEN (= payload length), PAYLOAD, CRC-16/CCITT-FALSE over SEQ..PAYLOAD, high
// byte first (crc16.hpp).
//
// Resynchronisation rule (FrameParser, and the board's decoder rtl/link/tva_frame_rx.sv with its
// cycle model frame_rx_model.hpp: one rule, so host and board pick up the same frames). The
// parser keeps a sliding window of the last N = kHeaderBytes + payload_bytes + kCrcBytes bytes
// received since it was last cleared. After every byte that fills or slides a full window:
//   if window[kSofIndex] == kSof and window[kLenIndex] == payload_bytes (a "candidate"):
//     CRC over window[1..N-1] == 0 (the frame's own CRC bytes included: residue 0)
//       -> the frame is accepted (push returns it) and the window is CLEARED: none of its bytes
//          is looked at again;
//     otherwise -> rejected (bad_crc() counts it) and the window keeps sliding, so an SOF
//          inside the rejected bytes is still found.
// Consequence: a good frame is found directly after any garbage, truncated frame or corrupted
// frame, with or without a gap, unless garbage and the frame's first bytes together happen to
// form a candidate with a valid CRC (probability 2^-16 per such candidate; a window whose
// SOF/LEN are right and which differs from a sent frame in 1..3 bits, or in one burst of up to 16
// bits, is never accepted: crc16.hpp / README.md).
// flush() clears the window (the board's decoder does the same on a framing error or break).
#ifndef TVA_HLS_LINK_FRAME_HPP
#define TVA_HLS_LINK_FRAME_HPP

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "link/crc16.hpp"
#include "link/protocol.hpp"

namespace tva::hls::link {

// The largest payload LEN can describe.
inline constexpr int kMaxPayloadBytes = 255;

// SOF, seq, LEN, payload, CRC (high byte first). Throws std::invalid_argument for a payload
// longer than kMaxPayloadBytes.
std::vector<std::uint8_t> encode_frame(std::uint8_t seq, std::span<const std::uint8_t> payload);

struct Frame {
  std::uint8_t seq = 0;
  std::vector<std::uint8_t> payload;
  friend bool operator==(const Frame&, const Frame&) = default;
};

class FrameParser {
 public:
  // Frames of `payload_bytes` payload bytes (1 .. kMaxPayloadBytes, else std::invalid_argument).
  explicit FrameParser(int payload_bytes);

  // One received byte; returns the frame it completes, if any (see the rule above).
  std::optional<Frame> push(std::uint8_t b);
  // Clears the window (framing error, break, timeout): bytes before it never form a frame.
  void flush();

  int payload_bytes() const { return payload_bytes_; }
  int frame_bytes() const { return static_cast<int>(ring_.size()); }
  // Bytes currently in the window (0 .. frame_bytes()).
  int fill() const { return fill_; }

  // Counters since construction.
  std::uint64_t bytes() const { return bytes_; }      // bytes pushed
  std::uint64_t frames() const { return frames_; }    // frames accepted
  std::uint64_t bad_crc() const { return bad_crc_; }  // candidate windows rejected by the CRC
  std::uint64_t flushes() const { return flushes_; }  // flush() calls

 private:
  std::uint8_t at(int k) const;  // window byte k, 0 = oldest (k < fill_)

  int payload_bytes_;
  std::vector<std::uint8_t> ring_;  // frame_bytes() slots; the window is fill_ bytes from head_
  int head_ = 0;
  int fill_ = 0;
  std::uint64_t bytes_ = 0;
  std::uint64_t frames_ = 0;
  std::uint64_t bad_crc_ = 0;
  std::uint64_t flushes_ = 0;
};

}  // namespace tva::hls::link

#endif  // TVA_HLS_LINK_FRAME_HPP
