// wire.hpp - payload packing of the serial link (protocol.hpp is the specification): the request's
// fixed-point fields to and from their 25-byte bit-packed payload, and the response payload
// (response.hpp) to and from the allocator's FxResponse.
//
// Request. Every field travels as the raw pattern of its request type (FxRequest, config.hpp)
// NARROWED IN RANGE ONLY: pack_request saturates the pattern to the field's wire width
// (WireField::bits; signed fields to [-2^(b-1), 2^(b-1) - 1], unsigned to [0, 2^b - 1]) and
// writes the fields LSB first in the order kappa[0..3], fz[0..3], mu, v, mz_ref, tt into a
// little-endian bit string (bit b of the payload is bit b % 8 of byte b / 8); the unused top bit
// is 0. unpack_request sign- or zero-extends each field back to its request type and ignores the
// unused bit; t_prev does not travel and comes from the caller (the board's own previous command).
// on_wire(q) = unpack_request(pack_request(q), q.t_prev) is the request the board solves: equal to
// q whenever every field lies inside its wire range, else the fields saturated to it.
//
// Response: response.hpp (kept apart: it needs no request types); here only the adapters between
// its raw fields and FxResponse.
#ifndef TVA_HLS_LINK_WIRE_HPP
#define TVA_HLS_LINK_WIRE_HPP

#include <array>
#include <cstdint>
#include <span>

#include "alloc/pso_mpc.hpp"
#include "link/protocol.hpp"
#include "link/response.hpp"

namespace tva::hls::link {

using RequestPayload = std::array<std::uint8_t, kRequestPayloadBytes>;

// The raw pattern of a request field saturated to its wire width (zero-extended to 64 bits):
// what pack_request writes for a field whose request-type pattern is `raw` (zero-extended,
// type_width bits, as to_raw gives it).
std::uint64_t saturate_to_wire(std::uint64_t raw, const WireField& f);
// The request-type pattern (type_width bits, zero-extended) of a wire pattern: sign extension of
// the low f.bits bits for a signed field, zero extension for an unsigned one.
std::uint64_t extend_from_wire(std::uint64_t wire, const WireField& f);

RequestPayload pack_request(const FxRequest& q);
// Reads exactly kRequestPayloadBytes bytes; t_prev is the board's own previous command.
FxRequest unpack_request(std::span<const std::uint8_t, kRequestPayloadBytes> payload,
                         const TorqueT (&t_prev)[kWheels]);
FxRequest on_wire(const FxRequest& q);

// The response (response.hpp) from / to the allocator's FxResponse.
ResponsePayload pack_response(const FxResponse& r, ReplyCode reply);
// The torques and status of a response as fixed-point values (a refusal's torques are 0).
FxResponse to_fx_response(const ResponseFields& f);

}  // namespace tva::hls::link

#endif  // TVA_HLS_LINK_WIRE_HPP
