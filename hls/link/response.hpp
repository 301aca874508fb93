// response.hpp - the response payload of the serial link (protocol.hpp), without the allocator's
// request types, so that host tools and the fuzz target (tests/hls_link, built with clang) need
// only the configuration header.
//
// Byte 0 (STATUS): bits 1:0 the AllocStatus pattern (0 ok, 1 total clamped), bits 3:2 the
// ReplyCode, bits 7:4 zero. Bytes 1..9: tc[0..3], each the 18-bit TorqueT pattern, packed LSB
// first from byte 1 bit 0 (wheel order FL FR RL RR); all zero in a refusal. 80 bits: no padding.
#ifndef TVA_HLS_LINK_RESPONSE_HPP
#define TVA_HLS_LINK_RESPONSE_HPP

#include <array>
#include <cstdint>
#include <span>

#include "link/protocol.hpp"

namespace tva::hls::link {

using ResponsePayload = std::array<std::uint8_t, kResponsePayloadBytes>;
using TorqueT = Cfg::TorqueT;
using StatusT = Cfg::StatusT;

// The fields of a response payload. Raw patterns: status is the StatusT pattern (2 bits),
// tc[i] the TorqueT pattern of wheel i (18 bits, zero-extended). ok is false for a payload the
// host must not use: nonzero reserved bits (STATUS 7:4), an unknown reply code, an AllocStatus
// other than 0 / 1, or a refusal whose torques are not all zero; the other members then still
// hold what the payload says.
struct ResponseFields {
  ReplyCode reply = ReplyCode::kSolved;
  std::uint8_t status = 0;
  std::array<std::uint32_t, kWheels> tc{};
  bool ok = false;
};

// Throws std::invalid_argument for a reply code other than kSolved / kRefused or a status other
// than 0 / 1 (nothing the board sends). A refusal carries zero torques whatever `tc` holds.
ResponsePayload pack_response(const StatusT& status, ReplyCode reply,
                              const TorqueT (&tc)[kWheels]);
// Reads exactly kResponsePayloadBytes bytes.
ResponseFields unpack_response(std::span<const std::uint8_t, kResponsePayloadBytes> payload);

}  // namespace tva::hls::link

#endif  // TVA_HLS_LINK_RESPONSE_HPP
