// frame.cpp - encode_frame and FrameParser (frame.hpp).
#include "link/frame.hpp"

#include <stdexcept>
#include <string>

namespace tva::hls::link {

std::vector<std::uint8_t> encode_frame(std::uint8_t seq, std::span<const std::uint8_t> payload) {
  if (payload.size() > static_cast<std::size_t>(kMaxPayloadBytes)) {
    throw std::invalid_argument("encode_frame: payload of " + std::to_string(payload.size()) +
                                " bytes, LEN holds at most " + std::to_string(kMaxPayloadBytes));
  }
  std::vector<std::uint8_t> f(kHeaderBytes + payload.size() + kCrcBytes);
  f[kSofIndex] = kSof;
  f[kSeqIndex] = seq;
  f[kLenIndex] = static_cast<std::uint8_t>(payload.size());
  for (std::size_t k = 0; k < payload.size(); ++k) f[kHeaderBytes + k] = payload[k];
  const std::size_t crc_at = kHeaderBytes + payload.size();
  const std::uint16_t crc = crc16(std::span<const std::uint8_t>(f).subspan(kSeqIndex, crc_at - kSeqIndex));
  f[crc_at] = static_cast<std::uint8_t>(crc >> 8);
  f[crc_at + 1] = static_cast<std::uint8_t>(crc & 0xFFu);
  return f;
}

FrameParser::FrameParser(int payload_bytes) : payload_bytes_(payload_bytes) {
  if (payload_bytes < 1 || payload_bytes > kMaxPayloadBytes) {
    throw std::invalid_argument("FrameParser: payload_bytes = " + std::to_string(payload_bytes) +
                                ", must be 1 .. " + std::to_string(kMaxPayloadBytes));
  }
  ring_.assign(static_cast<std::size_t>(kHeaderBytes + payload_bytes + kCrcBytes), 0);
}

std::uint8_t FrameParser::at(int k) const {
  int i = head_ + k;  // head_, k < frame_bytes(): one wrap at most
  if (i >= frame_bytes()) i -= frame_bytes();
  return ring_[static_cast<std::size_t>(i)];
}

void FrameParser::flush() {
  fill_ = 0;
  head_ = 0;
  ++flushes_;
}

std::optional<Frame> FrameParser::push(std::uint8_t b) {
  const int n = frame_bytes();
  ++bytes_;
  if (fill_ < n) {
    ring_[static_cast<std::size_t>(head_ + fill_)] = b;  // head_ is 0 until the ring is full
    ++fill_;
  } else {
    ring_[static_cast<std::size_t>(head_)] = b;  // the oldest byte leaves, b is the newest
    head_ = head_ + 1 == n ? 0 : head_ + 1;
  }
  if (fill_ < n || at(kSofIndex) != kSof || at(kLenIndex) != payload_bytes_) return std::nullopt;
  std::uint16_t r = kCrcInit;
  for (int k = kSeqIndex; k < n; ++k) r = crc16_step(r, at(k));
  if (r != 0) {
    ++bad_crc_;
    return std::nullopt;
  }
  Frame f;
  f.seq = at(kSeqIndex);
  f.payload.resize(static_cast<std::size_t>(payload_bytes_));
  for (int k = 0; k < payload_bytes_; ++k) f.payload[static_cast<std::size_t>(k)] = at(kHeaderBytes + k);
  ++frames_;
  fill_ = 0;
  head_ = 0;
  return f;
}

}  // namespace tva::hls::link
