// response.cpp - response payload packing (response.hpp, protocol.hpp).
#include "link/response.hpp"

#include <stdexcept>
#include <string>

#include "link/bits.hpp"

namespace tva::hls::link {
namespace {

constexpr int kTcBitOffset = 8 * kStatusBytes;
constexpr int kReplyBits = 2;  // STATUS bits 3:2 (protocol.hpp)
constexpr std::uint8_t kStatusMask = (1u << kAllocStatusBits) - 1;
constexpr std::uint8_t kReplyMask = (1u << kReplyBits) - 1;
constexpr std::uint8_t kReservedMask =
    static_cast<std::uint8_t>(0xFFu & ~(kStatusMask | (kReplyMask << kReplyShift)));
static_assert(kReservedMask == 0xF0, "STATUS bits 7:4 are reserved (protocol.hpp)");
static_assert(kReplyShift + kReplyBits <= kTcBitOffset);
static_assert(kResponseBits == 8 * kResponsePayloadBytes, "the response has no padding bits");

bool known_reply(ReplyCode c) { return c == ReplyCode::kSolved || c == ReplyCode::kRefused; }
bool known_status(std::uint64_t s) {
  return s == static_cast<std::uint64_t>(AllocStatus::kOk) ||
         s == static_cast<std::uint64_t>(AllocStatus::kTotalClamped);
}

}  // namespace

ResponsePayload pack_response(const StatusT& status, ReplyCode reply,
                              const TorqueT (&tc)[kWheels]) {
  if (!known_reply(reply)) {
    throw std::invalid_argument("pack_response: unknown reply code " +
                                std::to_string(static_cast<int>(reply)));
  }
  const std::uint64_t s = to_raw(status);
  if (!known_status(s)) {
    throw std::invalid_argument("pack_response: unknown status " + std::to_string(s));
  }
  ResponsePayload p;
  bits::Writer<kResponsePayloadBytes> w(p);
  w.put(s, kAllocStatusBits);
  w.put(0, kReplyShift - kAllocStatusBits);
  w.put(static_cast<std::uint64_t>(reply), kReplyBits);
  w.put(0, kTcBitOffset - kReplyShift - kReplyBits);
  for (int i = 0; i < kWheels; ++i) {
    w.put(reply == ReplyCode::kRefused ? 0 : to_raw(tc[i]), kTorqueBits);
  }
  return p;
}

ResponseFields unpack_response(std::span<const std::uint8_t, kResponsePayloadBytes> payload) {
  ResponseFields f;
  const std::uint8_t st = payload[0];
  f.status = static_cast<std::uint8_t>(st & kStatusMask);
  f.reply = static_cast<ReplyCode>((st >> kReplyShift) & kReplyMask);
  bits::Reader<kResponsePayloadBytes> r(payload);
  r.get(kTcBitOffset);
  bool tc_zero = true;
  for (int i = 0; i < kWheels; ++i) {
    f.tc[i] = static_cast<std::uint32_t>(r.get(kTorqueBits));
    tc_zero = tc_zero && f.tc[i] == 0;
  }
  f.ok = (st & kReservedMask) == 0 && known_reply(f.reply) && known_status(f.status) &&
         (f.reply != ReplyCode::kRefused || tc_zero);
  return f;
}

}  // namespace tva::hls::link
