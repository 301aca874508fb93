// link_client.cpp - see link_client.hpp.
#include "link_client.hpp"

#include <algorithm>
#include <stdexcept>

#include "alloc/csim_allocator.hpp"
#include "alloc/cycle_model.hpp"
#include "link/bits.hpp"
#include "link/protocol.hpp"
#include "link/response.hpp"
#include "link/wire.hpp"

namespace tva::link {

namespace hl = hls::link;

double nominal_loop_us(long long baud) {
  const double char_us = 1e6 * hl::kBitsPerChar / static_cast<double>(baud);
  const double solve_us = 1e6 * static_cast<double>(hls::solve_cycles()) /
                          static_cast<double>(hl::kBoardClockHz);
  return (hl::kRequestFrameBytes + hl::kResponseFrameBytes) * char_us + solve_us;
}

LinkAllocator::LinkAllocator(std::string name, std::unique_ptr<Transport> transport,
                             double deadline_us)
    : name_(std::move(name)),
      transport_(std::move(transport)),
      deadline_us_(deadline_us),
      parser_(hl::kResponsePayloadBytes),
      fallback_(hls::kVp) {
  if (!transport_) throw std::invalid_argument("LinkAllocator: no transport");
  if (!(deadline_us > 0.0)) throw std::invalid_argument("LinkAllocator: deadline must be > 0");
}

void LinkAllocator::reset() {
  transport_->clear_board();
  board_tprev_known_ = true;
  board_tprev_.fill(0);
  parser_.flush();
  fallback_.reset();
}

AllocResponse LinkAllocator::allocate(const AllocRequest& r) {
  validate(r, hls::kVp);
  const hls::FxRequest q = hls::quantise_request<hls::FxConfig>(r);
  const auto payload = hl::pack_request(q);
  const std::uint8_t seq = seq_++;
  std::array<std::uint64_t, kWheels> tprev{};
  for (int i = 0; i < kWheels; ++i) tprev[i] = hls::to_raw(q.t_prev[i]);
  std::vector<std::uint8_t> frame;
  if (board_tprev_known_ && tprev == board_tprev_) {
    frame = hl::encode_frame(seq, payload);
  } else {
    std::array<std::uint8_t, hl::kRequestTprevPayloadBytes - hl::kRequestPayloadBytes> tail{};
    hl::bits::Writer<tail.size()> w(tail);
    for (int i = 0; i < kWheels; ++i) w.put(tprev[i], hl::kTorqueBits);
    std::vector<std::uint8_t> longp(payload.begin(), payload.end());
    longp.insert(longp.end(), tail.begin(), tail.end());
    frame = hl::encode_frame(seq, longp);
    ++stats_.long_requests;
  }
  ++stats_.requests;
  last_answered_ = false;
  const std::uint64_t bad_before = parser_.bad_crc();
  const double t0 = transport_->now_us();
  transport_->write(frame);
  AllocResponse out;
  bool done = false;
  bool refused = false;
  while (!done) {
    const double left = deadline_us_ - (transport_->now_us() - t0);
    if (left <= 0.0) break;
    for (const std::uint8_t b : transport_->read(left)) {
      const auto f = parser_.push(b);
      if (!f) continue;
      if (f->seq != seq) {
        ++stats_.stale;
        continue;
      }
      hl::ResponseFields fields;
      try {
        fields = hl::unpack_response(std::span<const std::uint8_t, hl::kResponsePayloadBytes>(
            f->payload.data(), hl::kResponsePayloadBytes));
      } catch (const std::invalid_argument&) {
        ++stats_.bad_frames;
        continue;
      }
      if (fields.reply == hl::ReplyCode::kRefused) {
        refused = true;
      } else {
        out = hls::to_response<hls::FxConfig>(hl::to_fx_response(fields));
      }
      done = true;
      break;
    }
  }
  stats_.bad_frames += parser_.bad_crc() - bad_before;
  if (done && !refused) {
    ++stats_.answered;
    board_tprev_known_ = true;
    for (int i = 0; i < kWheels; ++i) board_tprev_[i] = hls::to_raw(hls::FxConfig::TorqueT(out.tc[i]));
    last_answered_ = true;
    const double lat = transport_->last_latency_us();
    if (lat >= 0.0) {
      stats_.latency_us_min = stats_.latency_count == 0 ? lat : std::min(stats_.latency_us_min, lat);
      stats_.latency_us_max = std::max(stats_.latency_us_max, lat);
      stats_.latency_us_sum += lat;
      ++stats_.latency_count;
    }
    return out;
  }
  board_tprev_known_ = false;  // the board may have solved (answer lost) or not (refused)
  if (refused) {
    ++stats_.refused;
  } else {
    ++stats_.timeouts;
  }
  return fallback_.allocate(r);
}

}  // namespace tva::link
