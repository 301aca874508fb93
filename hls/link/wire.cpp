// wire.cpp - request payload packing and the FxResponse adapters (wire.hpp, protocol.hpp).
#include "link/wire.hpp"

#include <stdexcept>

#include "link/bits.hpp"

namespace tva::hls::link {
namespace {

using Writer = bits::Writer<kRequestPayloadBytes>;
using Reader = bits::Reader<kRequestPayloadBytes>;

template <class T>
void put_field(Writer& w, const T& value, const WireField& f) {
  static_assert(T::width <= 64);
  w.put(saturate_to_wire(to_raw(value), f), f.bits);
}

template <class T>
T get_field(Reader& r, const WireField& f) {
  return from_raw<T>(static_cast<long long>(extend_from_wire(r.get(f.bits), f)));
}

}  // namespace

std::uint64_t saturate_to_wire(std::uint64_t raw, const WireField& f) {
  if (f.is_signed) {
    const std::int64_t v = bits::sign_extend(raw, f.type_width);
    const std::int64_t hi = (std::int64_t{1} << (f.bits - 1)) - 1;
    const std::int64_t lo = -hi - 1;
    const std::int64_t s = v > hi ? hi : (v < lo ? lo : v);
    return static_cast<std::uint64_t>(s) & bits::mask_of(f.bits);
  }
  const std::uint64_t v = raw & bits::mask_of(f.type_width);
  return v > bits::mask_of(f.bits) ? bits::mask_of(f.bits) : v;
}

std::uint64_t extend_from_wire(std::uint64_t wire, const WireField& f) {
  const std::uint64_t w = wire & bits::mask_of(f.bits);
  if (!f.is_signed) return w;
  return static_cast<std::uint64_t>(bits::sign_extend(w, f.bits)) & bits::mask_of(f.type_width);
}

RequestPayload pack_request(const FxRequest& q) {
  RequestPayload p;
  Writer w(p);
  for (int i = 0; i < kWheels; ++i) put_field(w, q.kappa[i], kKappaField);
  for (int i = 0; i < kWheels; ++i) put_field(w, q.fz[i], kFzField);
  put_field(w, q.mu, kMuField);
  put_field(w, q.v, kSpeedField);
  put_field(w, q.mz_ref, kMzRefField);
  put_field(w, q.tt, kTotalField);
  if (w.pos() != kRequestBits) throw std::logic_error("pack_request: fields and kRequestBits differ");
  return p;
}

FxRequest unpack_request(std::span<const std::uint8_t, kRequestPayloadBytes> payload,
                         const TorqueT (&t_prev)[kWheels]) {
  using C = Cfg;
  FxRequest q;
  Reader r(payload);
  for (int i = 0; i < kWheels; ++i) q.kappa[i] = get_field<C::KappaT>(r, kKappaField);
  for (int i = 0; i < kWheels; ++i) q.fz[i] = get_field<C::FzT>(r, kFzField);
  q.mu = get_field<C::MuT>(r, kMuField);
  q.v = get_field<C::SpeedT>(r, kSpeedField);
  q.mz_ref = get_field<C::MzRefT>(r, kMzRefField);
  q.tt = get_field<C::TotalT>(r, kTotalField);
  for (int i = 0; i < kWheels; ++i) q.t_prev[i] = t_prev[i];
  return q;
}

FxRequest on_wire(const FxRequest& q) {
  const RequestPayload p = pack_request(q);
  return unpack_request(p, q.t_prev);
}

ResponsePayload pack_response(const FxResponse& r, ReplyCode reply) {
  return pack_response(r.status, reply, r.tc);
}

FxResponse to_fx_response(const ResponseFields& f) {
  FxResponse r;
  for (int i = 0; i < kWheels; ++i) {
    r.tc[i] = f.reply == ReplyCode::kRefused ? TorqueT(0)
                                             : from_raw<TorqueT>(static_cast<long long>(f.tc[i]));
  }
  r.status = StatusT(f.status);
  return r;
}

}  // namespace tva::hls::link
