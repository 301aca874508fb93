// test_wire.cpp - hls/link/wire.hpp and response.hpp: the request's bit layout (every field at the
// offset the protocol's order gives, LSB first, little-endian bytes), round trips of random
// requests inside the wire ranges, saturation at and beyond every range edge, the unused bit;
// the response's layout, round trips, refusal and rejection of malformed payloads.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "link/response.hpp"
#include "link/wire.hpp"

namespace {

namespace l = tva::hls::link;
using tva::hls::FxRequest;
using tva::hls::FxResponse;
using tva::hls::from_raw;
using tva::hls::to_raw;
using C = tva::hls::FxConfig;
using tva::kWheels;

// One request field, addressed independently of wire.cpp: its WireField, its position in the
// protocol's order (kappa[0..3], fz[0..3], mu, v, mz_ref, tt) and accessors of its raw pattern.
struct FieldRef {
  std::string name;
  l::WireField f;
  int offset;  // first payload bit, from the order and widths in protocol.hpp
  std::uint64_t (*get)(const FxRequest&, int);
  void (*set)(FxRequest&, int, std::int64_t);  // from a signed / unsigned integer value
  int index;
};

template <class T>
void set_value(T& t, std::int64_t v) {
  t = from_raw<T>(static_cast<long long>(v));
}

std::vector<FieldRef> fields() {
  std::vector<FieldRef> v;
  int off = 0;
  for (int i = 0; i < kWheels; ++i) {
    v.push_back({"kappa[" + std::to_string(i) + "]", l::kKappaField, off,
                 [](const FxRequest& q, int k) { return to_raw(q.kappa[k]); },
                 [](FxRequest& q, int k, std::int64_t x) { set_value(q.kappa[k], x); }, i});
    off += l::kKappaField.bits;
  }
  for (int i = 0; i < kWheels; ++i) {
    v.push_back({"fz[" + std::to_string(i) + "]", l::kFzField, off,
                 [](const FxRequest& q, int k) { return to_raw(q.fz[k]); },
                 [](FxRequest& q, int k, std::int64_t x) { set_value(q.fz[k], x); }, i});
    off += l::kFzField.bits;
  }
  v.push_back({"mu", l::kMuField, off, [](const FxRequest& q, int) { return to_raw(q.mu); },
               [](FxRequest& q, int, std::int64_t x) { set_value(q.mu, x); }, 0});
  off += l::kMuField.bits;
  v.push_back({"v", l::kSpeedField, off, [](const FxRequest& q, int) { return to_raw(q.v); },
               [](FxRequest& q, int, std::int64_t x) { set_value(q.v, x); }, 0});
  off += l::kSpeedField.bits;
  v.push_back({"mz_ref", l::kMzRefField, off,
               [](const FxRequest& q, int) { return to_raw(q.mz_ref); },
               [](FxRequest& q, int, std::int64_t x) { set_value(q.mz_ref, x); }, 0});
  off += l::kMzRefField.bits;
  v.push_back({"tt", l::kTotalField, off, [](const FxRequest& q, int) { return to_raw(q.tt); },
               [](FxRequest& q, int, std::int64_t x) { set_value(q.tt, x); }, 0});
  off += l::kTotalField.bits;
  EXPECT_EQ(off, l::kRequestBits);
  return v;
}

// The integer value range of a field on the wire and in its request type.
struct Range {
  std::int64_t lo, hi;
};
Range wire_range(const l::WireField& f) {
  if (f.is_signed) return {-(std::int64_t{1} << (f.bits - 1)), (std::int64_t{1} << (f.bits - 1)) - 1};
  return {0, (std::int64_t{1} << f.bits) - 1};
}
Range type_range(const l::WireField& f) {
  if (f.is_signed) {
    return {-(std::int64_t{1} << (f.type_width - 1)), (std::int64_t{1} << (f.type_width - 1)) - 1};
  }
  return {0, (std::int64_t{1} << f.type_width) - 1};
}
std::int64_t value_of(std::uint64_t raw, const l::WireField& f) {
  if (!f.is_signed) return static_cast<std::int64_t>(raw);
  const std::uint64_t m = 1ull << (f.type_width - 1);
  return static_cast<std::int64_t>((raw ^ m) - m);
}

// A request with every field zero, each member assigned: a default-constructed ac_fixed is
// uninitialised in ac_types (the project's types zero it).
FxRequest zero_request() {
  FxRequest q;
  for (int i = 0; i < tva::kWheels; ++i) {
    q.kappa[i] = 0;
    q.fz[i] = 0;
    q.t_prev[i] = 0;
  }
  q.mu = 0;
  q.v = 0;
  q.mz_ref = 0;
  q.tt = 0;
  return q;
}

FxRequest random_request(std::mt19937_64& rng, const std::vector<FieldRef>& fs) {
  FxRequest q = zero_request();
  for (const auto& fr : fs) {
    const Range r = wire_range(fr.f);
    fr.set(q, fr.index, r.lo + static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(r.hi - r.lo + 1)));
  }
  for (int i = 0; i < kWheels; ++i) {
    q.t_prev[i] = from_raw<l::TorqueT>(static_cast<long long>(rng() % (1u << l::kTorqueBits)));
  }
  return q;
}

void expect_same(const FxRequest& a, const FxRequest& b, const std::vector<FieldRef>& fs) {
  for (const auto& fr : fs) {
    ASSERT_EQ(fr.get(a, fr.index), fr.get(b, fr.index)) << fr.name;
  }
  for (int i = 0; i < kWheels; ++i) ASSERT_EQ(to_raw(a.t_prev[i]), to_raw(b.t_prev[i]));
}

bool payload_bit(const l::RequestPayload& p, int b) { return (p[b / 8] >> (b % 8)) & 1u; }

TEST(LinkWire, RequestFieldWidthsMatchTheProtocolTable) {
  // The widths and signedness of protocol.hpp's table, and the request types they extend to.
  EXPECT_EQ(l::kKappaField.bits, 15);
  EXPECT_EQ(l::kFzField.bits, 17);
  EXPECT_EQ(l::kMuField.bits, 17);
  EXPECT_EQ(l::kSpeedField.bits, 16);
  EXPECT_EQ(l::kMzRefField.bits, 18);
  EXPECT_EQ(l::kTotalField.bits, 20);
  EXPECT_TRUE(l::kKappaField.is_signed && l::kMzRefField.is_signed && l::kTotalField.is_signed);
  EXPECT_FALSE(l::kFzField.is_signed || l::kMuField.is_signed || l::kSpeedField.is_signed);
  // ac_types declares ac_fixed<>::width without defining it: EXPECT_EQ binds a reference, so
  // the width is copied into a value first (the project's types define it).
  constexpr int kappa_width = C::KappaT::width, total_width = C::TotalT::width;
  EXPECT_EQ(l::kKappaField.type_width, kappa_width);
  EXPECT_EQ(l::kTotalField.type_width, total_width);
  EXPECT_EQ(l::kRequestBits, 199);
  EXPECT_EQ(l::kRequestPayloadBytes, 25);
}

TEST(LinkWire, EveryRequestBitLandsAtItsOffsetLsbFirst) {
  const auto fs = fields();
  for (const auto& fr : fs) {
    for (int j = 0; j < fr.f.bits; ++j) {
      FxRequest q = zero_request();
      // The wire pattern with only bit j set: 2^j, or for a signed field's top bit the minimum.
      const bool sign_bit = fr.f.is_signed && j == fr.f.bits - 1;
      fr.set(q, fr.index, sign_bit ? wire_range(fr.f).lo : (std::int64_t{1} << j));
      const l::RequestPayload p = l::pack_request(q);
      for (int b = 0; b < 8 * l::kRequestPayloadBytes; ++b) {
        ASSERT_EQ(payload_bit(p, b), b == fr.offset + j)
            << fr.name << " bit " << j << ": payload bit " << b;
      }
    }
  }
  // Spot check of the byte order with hand-computed bytes: kappa[1] = 1 LSB is payload bit 15,
  // byte 1 bit 7; tt = -1 fills the last 20 bits 179..198 (byte 22 bits 3.., 23, 24 bits 0..6).
  FxRequest q = zero_request();
  q.kappa[1] = from_raw<C::KappaT>(1);
  l::RequestPayload p = l::pack_request(q);
  EXPECT_EQ(p[1], 0x80);
  q = zero_request();
  q.tt = from_raw<C::TotalT>(-1);
  p = l::pack_request(q);
  EXPECT_EQ(p[22], 0xF8);
  EXPECT_EQ(p[23], 0xFF);
  EXPECT_EQ(p[24], 0x7F);  // bit 199 is not used: 0
}

TEST(LinkWire, RandomRequestsInsideTheWireRangesRoundTrip) {
  const auto fs = fields();
  std::mt19937_64 rng(2024);
  for (int t = 0; t < 20000; ++t) {
    const FxRequest q = random_request(rng, fs);
    const FxRequest w = l::on_wire(q);
    expect_same(w, q, fs);
    if (HasFatalFailure()) FAIL() << "request " << t;
    // t_prev comes from the caller, not from the payload.
    l::TorqueT other[kWheels];
    for (int i = 0; i < kWheels; ++i) other[i] = from_raw<l::TorqueT>(static_cast<long long>(i * 1000 + 7));
    const FxRequest u = l::unpack_request(l::pack_request(q), other);
    for (int i = 0; i < kWheels; ++i) ASSERT_EQ(to_raw(u.t_prev[i]), to_raw(other[i]));
    // pack(unpack(p)) == p for the payload (bit 199 is 0 on transmit).
    ASSERT_EQ(l::pack_request(u), l::pack_request(q));
  }
}

TEST(LinkWire, SaturationAtAndBeyondEveryRangeEdge) {
  const auto fs = fields();
  int checked = 0, saturated = 0;
  for (const auto& fr : fs) {
    const Range w = wire_range(fr.f);
    const Range t = type_range(fr.f);
    std::vector<std::int64_t> vals = {w.lo, w.lo + 1, w.hi - 1, w.hi, 0, 1, t.lo, t.hi,
                                      t.lo + 1, t.hi - 1};
    if (w.lo > t.lo) vals.push_back(w.lo - 1);
    if (w.hi < t.hi) vals.push_back(w.hi + 1);
    if (fr.f.is_signed) vals.push_back(-1);
    for (const std::int64_t v : vals) {
      FxRequest q = zero_request();  // every other field zero (see zero_request)
      fr.set(q, fr.index, v);
      const FxRequest o = l::on_wire(q);
      const std::int64_t want = v < w.lo ? w.lo : (v > w.hi ? w.hi : v);
      ASSERT_EQ(value_of(fr.get(o, fr.index), fr.f), want) << fr.name << " value " << v;
      // The other fields stay zero.
      for (const auto& other : fs) {
        if (&other != &fr) {
          ASSERT_EQ(other.get(o, other.index), 0u) << fr.name << " -> " << other.name;
        }
      }
      // saturate_to_wire / extend_from_wire agree with the round trip.
      ASSERT_EQ(value_of(l::extend_from_wire(l::saturate_to_wire(fr.get(q, fr.index), fr.f), fr.f), fr.f),
                want);
      ++checked;
      saturated += want != v ? 1 : 0;
    }
  }
  // Every field except tt (wire = type width) has a range edge to saturate at, on both sides for
  // the signed ones: kappa x4 and mz_ref 2 x 4 values beyond, fz x4, mu, v 4 values above.
  EXPECT_GT(saturated, 40);
  EXPECT_GT(checked, 100);
  // Physical values: the wire edges are what protocol.hpp states.
  FxRequest q = zero_request();
  q.kappa[0] = C::KappaT(0.3);
  q.fz[0] = C::FzT(9000.0);
  q.mu = C::MuT(2.5);
  q.v = C::SpeedT(70.0);
  q.mz_ref = C::MzRefT(-9000.0);
  q.tt = C::TotalT(-2047.5);
  const FxRequest o = l::on_wire(q);
  EXPECT_DOUBLE_EQ(o.kappa[0].to_double(), 0.25 - 1.0 / 65536);
  EXPECT_DOUBLE_EQ(o.fz[0].to_double(), 8192.0 - 1.0 / 16);
  EXPECT_DOUBLE_EQ(o.mu.to_double(), 2.0 - 1.0 / 65536);
  EXPECT_DOUBLE_EQ(o.v.to_double(), 64.0 - 1.0 / 1024);
  EXPECT_DOUBLE_EQ(o.mz_ref.to_double(), -8192.0);
  EXPECT_DOUBLE_EQ(o.tt.to_double(), -2047.5);
}

TEST(LinkWire, UnusedRequestBitIsIgnoredOnReceive) {
  const auto fs = fields();
  std::mt19937_64 rng(5);
  const FxRequest q = random_request(rng, fs);
  l::RequestPayload p = l::pack_request(q);
  EXPECT_EQ(p[l::kRequestPayloadBytes - 1] >> (l::kRequestBits % 8), 0);
  p[l::kRequestPayloadBytes - 1] |= static_cast<std::uint8_t>(1u << (l::kRequestBits % 8));
  expect_same(l::unpack_request(p, q.t_prev), q, fs);
}

TEST(LinkWire, BrokenPayloadChangesTheRequest) {
  // Input check of the round trip itself: a flipped payload bit must show up in a field.
  const auto fs = fields();
  std::mt19937_64 rng(6);
  const FxRequest q = random_request(rng, fs);
  for (int b = 0; b < l::kRequestBits; ++b) {
    l::RequestPayload p = l::pack_request(q);
    p[b / 8] ^= static_cast<std::uint8_t>(1u << (b % 8));
    const FxRequest u = l::unpack_request(p, q.t_prev);
    bool differs = false;
    for (const auto& fr : fs) differs = differs || fr.get(u, fr.index) != fr.get(q, fr.index);
    ASSERT_TRUE(differs) << "payload bit " << b;
  }
}

// ---------------------------------------------------------------- response
l::ResponsePayload payload_of(std::uint8_t status, l::ReplyCode reply,
                              const std::array<std::int64_t, 4>& tc) {
  l::TorqueT t[kWheels];
  for (int i = 0; i < kWheels; ++i) t[i] = from_raw<l::TorqueT>(tc[static_cast<std::size_t>(i)]);
  return l::pack_response(l::StatusT(status), reply, t);
}

TEST(LinkWire, ResponseLayout) {
  // STATUS: bits 1:0 status, 3:2 reply; tc[0] from byte 1 bit 0, tc[1] from bit 8 + 18 = 26.
  l::ResponsePayload p = payload_of(1, l::ReplyCode::kSolved, {1, 1, 0, 0});
  EXPECT_EQ(p[0], 0x01);
  EXPECT_EQ(p[1], 0x01);
  EXPECT_EQ(p[2], 0x00);
  EXPECT_EQ(p[3], 0x04);  // bit 26 = byte 3 bit 2
  p = payload_of(0, l::ReplyCode::kSolved, {0, 0, 0, -1});
  // tc[3] = all ones in bits 62..79: byte 7 bits 6..7, bytes 8, 9.
  EXPECT_EQ(p[7], 0xC0);
  EXPECT_EQ(p[8], 0xFF);
  EXPECT_EQ(p[9], 0xFF);
  p = payload_of(1, l::ReplyCode::kRefused, {5, 6, 7, 8});
  EXPECT_EQ(p[0], 0x05);
  for (int k = 1; k < l::kResponsePayloadBytes; ++k) EXPECT_EQ(p[k], 0) << "refusal byte " << k;
}

TEST(LinkWire, ResponseRoundTrip) {
  std::mt19937_64 rng(77);
  for (int t = 0; t < 20000; ++t) {
    const std::uint8_t status = static_cast<std::uint8_t>(rng() & 1u);
    std::array<std::int64_t, 4> tc{};
    for (auto& x : tc) x = static_cast<std::int64_t>(rng() % (1u << l::kTorqueBits)) - (1 << (l::kTorqueBits - 1));
    const l::ResponsePayload p = payload_of(status, l::ReplyCode::kSolved, tc);
    const l::ResponseFields f = l::unpack_response(p);
    ASSERT_TRUE(f.ok);
    ASSERT_EQ(f.reply, l::ReplyCode::kSolved);
    ASSERT_EQ(f.status, status);
    for (int i = 0; i < kWheels; ++i) {
      ASSERT_EQ(f.tc[static_cast<std::size_t>(i)],
                static_cast<std::uint32_t>(tc[static_cast<std::size_t>(i)]) & ((1u << l::kTorqueBits) - 1));
    }
    // FxResponse adapters.
    const FxResponse r = l::to_fx_response(f);
    ASSERT_EQ(l::pack_response(r, l::ReplyCode::kSolved), p);
  }
  const l::ResponseFields refused = l::unpack_response(payload_of(0, l::ReplyCode::kRefused, {1, 2, 3, 4}));
  EXPECT_TRUE(refused.ok);
  EXPECT_EQ(refused.reply, l::ReplyCode::kRefused);
  for (const auto x : refused.tc) EXPECT_EQ(x, 0u);
}

TEST(LinkWire, MalformedResponsesAreRejected) {
  const l::ResponsePayload good = payload_of(0, l::ReplyCode::kSolved, {100, -100, 3, 0});
  ASSERT_TRUE(l::unpack_response(good).ok);
  for (int bit = 4; bit < 8; ++bit) {  // reserved STATUS bits
    l::ResponsePayload p = good;
    p[0] |= static_cast<std::uint8_t>(1u << bit);
    EXPECT_FALSE(l::unpack_response(p).ok) << "reserved bit " << bit;
  }
  for (int code = 2; code < 4; ++code) {  // unknown reply codes
    l::ResponsePayload p = good;
    p[0] = static_cast<std::uint8_t>((p[0] & ~0x0Cu) | (code << l::kReplyShift));
    const l::ResponseFields f = l::unpack_response(p);
    EXPECT_FALSE(f.ok) << "reply code " << code;
    EXPECT_EQ(static_cast<int>(f.reply), code);
  }
  for (int st = 2; st < 4; ++st) {  // AllocStatus values that do not exist
    l::ResponsePayload p = good;
    p[0] = static_cast<std::uint8_t>((p[0] & ~0x03u) | st);
    EXPECT_FALSE(l::unpack_response(p).ok) << "status " << st;
  }
  // A refusal with a nonzero torque.
  l::ResponsePayload p = payload_of(0, l::ReplyCode::kRefused, {0, 0, 0, 0});
  ASSERT_TRUE(l::unpack_response(p).ok);
  p[9] = 0x80;
  EXPECT_FALSE(l::unpack_response(p).ok);
  // The packer refuses what the board never sends.
  l::TorqueT t[kWheels]{};
  EXPECT_THROW(l::pack_response(l::StatusT(2), l::ReplyCode::kSolved, t), std::invalid_argument);
  EXPECT_THROW(l::pack_response(l::StatusT(0), static_cast<l::ReplyCode>(3), t), std::invalid_argument);
}

}  // namespace
