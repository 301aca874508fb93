// fuzz_frame_parser.cpp - libFuzzer target on the host side of the link: FrameParser (frame.hpp)
// and unpack_response / pack_response (response.hpp). Built with clang++
// -fsanitize=fuzzer,address,undefined (tests/hls_link/CMakeLists.txt), so any out-of-bounds
// access or undefined behaviour aborts; the properties below abort through __builtin_trap().
//
// Input: byte 0 picks the payload size of a third parser (1 .. 64, besides the request and
// response sizes), byte 1 a flush period (0 = never: flush all parsers before every byte whose
// index is a multiple of it); the rest is the byte stream.
// Properties:
//   - every accepted frame has the parser's size and a correct CRC (residue 0 over SEQ..CRC);
//   - re-encoding an accepted frame (encode_frame) gives back exactly the last frame_bytes()
//     bytes fed since the last flush;
//   - the counters agree with what was observed (frames(), bytes(), fill() within range);
//   - unpack_response reads exactly 10 bytes (each call reads a copy in a heap block of exactly
//     that size, so AddressSanitizer catches a read beyond it), on every accepted response
//     payload and on the input's first and last 10 stream bytes: an accepted payload re-packs to
//     the same bytes, a rejected one really breaks a rule (reserved bits, reply code, status,
//     refusal torques).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <vector>

#include "link/crc16.hpp"
#include "link/frame.hpp"
#include "link/response.hpp"

namespace {

namespace l = tva::hls::link;

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void check_response(const std::uint8_t* src) {
  // Exactly kResponsePayloadBytes on the heap (allocated once): one byte more read is an ASan
  // report.
  static const std::unique_ptr<std::uint8_t[]> buf(new std::uint8_t[l::kResponsePayloadBytes]);
  std::memcpy(buf.get(), src, l::kResponsePayloadBytes);
  const std::span<const std::uint8_t, l::kResponsePayloadBytes> p(buf.get(), l::kResponsePayloadBytes);
  const l::ResponseFields f = l::unpack_response(p);
  const std::uint8_t st = buf[0];
  const bool reserved = (st & 0xF0u) != 0;
  const unsigned reply = (st >> l::kReplyShift) & 3u;
  const unsigned status = st & 3u;
  bool tc_zero = true;
  for (const auto t : f.tc) {
    check(t < (1u << l::kTorqueBits));
    tc_zero = tc_zero && t == 0;
  }
  const bool valid = !reserved && reply <= 1 && status <= 1 && (reply != 1 || tc_zero);
  check(f.ok == valid);
  check(f.status == status && static_cast<unsigned>(f.reply) == reply);
  if (f.ok) {
    l::TorqueT tc[tva::kWheels];
    for (int i = 0; i < tva::kWheels; ++i) {
      tc[i] = tva::hls::from_raw<l::TorqueT>(static_cast<long long>(f.tc[static_cast<std::size_t>(i)]));
    }
    const l::ResponsePayload again = l::pack_response(l::StatusT(f.status), f.reply, tc);
    check(std::memcmp(again.data(), buf.get(), l::kResponsePayloadBytes) == 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const int custom = 1 + data[0] % 64;
  const std::size_t flush_period = data[1];
  l::FrameParser parsers[3] = {l::FrameParser(l::kRequestPayloadBytes),
                               l::FrameParser(l::kResponsePayloadBytes), l::FrameParser(custom)};
  std::uint64_t accepted[3] = {0, 0, 0};
  std::vector<std::uint8_t> since_flush;
  std::uint64_t pushed = 0;
  for (std::size_t i = 2; i < size; ++i) {
    if (flush_period != 0 && i % flush_period == 0) {
      for (auto& p : parsers) p.flush();
      since_flush.clear();
    }
    since_flush.push_back(data[i]);
    ++pushed;
    for (int k = 0; k < 3; ++k) {
      l::FrameParser& p = parsers[k];
      const std::optional<l::Frame> f = p.push(data[i]);
      check(p.fill() >= 0 && p.fill() <= p.frame_bytes());
      if (!f) continue;
      ++accepted[k];
      check(static_cast<int>(f->payload.size()) == p.payload_bytes());
      check(p.fill() == 0);
      const std::vector<std::uint8_t> enc = l::encode_frame(f->seq, f->payload);
      check(static_cast<int>(enc.size()) == p.frame_bytes());
      check(since_flush.size() >= enc.size());
      check(std::memcmp(enc.data(), since_flush.data() + since_flush.size() - enc.size(), enc.size()) == 0);
      check(l::crc16(std::span<const std::uint8_t>(enc).subspan(1)) == 0);
      if (p.payload_bytes() == l::kResponsePayloadBytes) check_response(f->payload.data());
    }
  }
  for (int k = 0; k < 3; ++k) {
    check(parsers[k].frames() == accepted[k]);
    check(parsers[k].bytes() == pushed);
  }
  // unpack_response on raw bytes: the first 10 after the control bytes and the last 10 of the
  // input (the end of libFuzzer's own exactly sized buffer).
  if (size >= 2 + static_cast<std::size_t>(l::kResponsePayloadBytes)) {
    check_response(data + 2);
    check_response(data + size - l::kResponsePayloadBytes);
  }
  return 0;
}
