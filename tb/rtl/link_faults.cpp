// link_faults.cpp - see link_faults.hpp.
#include "link_faults.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>
#include <vector>

#include "alloc/csim_allocator.hpp"
#include "alloc/cycle_model.hpp"
#include "alloc/pso_mpc.hpp"
#include "board_transport.hpp"
#include "link/frame.hpp"
#include "link/protocol.hpp"
#include "link/response.hpp"
#include "link/wire.hpp"

namespace tva::rtl {

namespace {

namespace hl = hls::link;
using C = hls::FxConfig;

// The board as the C simulation sees it: a PSO-MPC state and the previous command it holds.
struct BoardModel {
  hls::PsoMpc core;
  C::TorqueT tprev[kWheels] = {0, 0, 0, 0};
  hls::FxResponse solve(hls::FxRequest q) {
    for (int i = 0; i < kWheels; ++i) q.t_prev[i] = tprev[i];
    const hls::FxResponse r = core.run(hl::on_wire(q));
    for (int i = 0; i < kWheels; ++i) tprev[i] = r.tc[i];
    return r;
  }
};

struct Pending {
  std::uint8_t seq;
  hls::FxRequest q;
};

class Campaign {
 public:
  explicit Campaign(const FaultCampaignConfig& cfg) : cfg_(cfg), tr_(cfg.baud), g_(cfg.seed) {
    char_us_ = 1e6 * hl::kBitsPerChar / static_cast<double>(cfg.baud);
  }

  FaultCampaignResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    phase_random();
    phase_frames();
    res_.clocks = tr_.board().cycles();
    res_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res_;
  }

 private:
  std::vector<std::uint8_t> good_frame(const Pending& p) {
    const auto payload = hl::pack_request(p.q);
    return hl::encode_frame(p.seq, payload);
  }
  Pending next_good() {
    Pending p{static_cast<std::uint8_t>(seq_++), random_link_request(g_)};
    ++res_.good_requests;
    return p;
  }
  // Clocks until the line has been quiet (nothing to send, nothing received) for a solve plus a
  // response frame; every response goes to `got`.
  void drain(std::vector<hl::Frame>& got) {
    const double quiet_us = 1e6 * hls::solve_cycles() / static_cast<double>(hl::kBoardClockHz) +
                            (hl::kResponseFrameBytes + 2) * char_us_;
    for (;;) {
      const auto bytes = tr_.read(quiet_us);
      for (auto b : bytes) {
        if (auto f = parser_.push(b)) got.push_back(*f);
      }
      if (!bytes.empty() || !tr_.line().tx_idle()) continue;
      // The host line fell idle during that read: one whole quiet period from now on, so that a
      // response to the last byte sent is not missed.
      const auto more = tr_.read(quiet_us);
      for (auto b : more) {
        if (auto f = parser_.push(b)) got.push_back(*f);
      }
      if (more.empty()) return;
    }
  }
  // Matches the responses of a batch against its good requests, in order.
  void check(const std::deque<Pending>& sent, const std::vector<hl::Frame>& got) {
    std::size_t k = 0;
    for (const hl::Frame& f : got) {
      while (k < sent.size() && sent[k].seq != f.seq) {
        ++res_.unanswered;
        ++k;
      }
      if (k == sent.size()) {
        ++res_.unexpected_replies;
        continue;
      }
      hl::ResponseFields fields;
      try {
        fields = hl::unpack_response(std::span<const std::uint8_t, hl::kResponsePayloadBytes>(
            f.payload.data(), hl::kResponsePayloadBytes));
      } catch (const std::invalid_argument&) {
        ++res_.unexpected_replies;
        ++k;
        continue;
      }
      if (fields.reply == hl::ReplyCode::kRefused) {
        ++res_.refused;
      } else {
        ++res_.solved;
        const hls::FxResponse want = model_.solve(sent[k].q);
        const hls::FxResponse have = hl::to_fx_response(fields);
        bool same = have.status == want.status;
        for (int i = 0; i < kWheels; ++i) {
          same = same && hls::to_raw(have.tc[i]) == hls::to_raw(want.tc[i]);
          res_.max_abs_torque = std::max(res_.max_abs_torque, std::abs(have.tc[i].to_double()));
        }
        if (!same) ++res_.torque_mismatches;
      }
      ++k;
    }
    res_.unanswered += sent.size() - k;
  }

  // Phase A: bursts of 1..2000 random bytes, each followed by one good request.
  void phase_random() {
    std::uniform_int_distribution<int> burst(1, 2000), byte(0, 255);
    while (res_.random_bytes < cfg_.random_bytes) {
      const auto n = std::min<std::uint64_t>(static_cast<std::uint64_t>(burst(g_)),
                                             cfg_.random_bytes - res_.random_bytes);
      std::vector<std::uint8_t> junk(n);
      for (auto& b : junk) b = static_cast<std::uint8_t>(byte(g_));
      res_.random_bytes += n;
      const Pending p = next_good();
      auto frame = good_frame(p);
      junk.insert(junk.end(), frame.begin(), frame.end());
      tr_.write(junk);
      std::vector<hl::Frame> got;
      drain(got);
      check(std::deque<Pending>{p}, got);
      if (cfg_.progress) cfg_.progress("random bytes", res_.random_bytes, cfg_.random_bytes);
    }
  }

  // Phase B: batches of frames back to back, corrupted ones among good ones.
  void phase_frames() {
    const double p_good = cfg_.good_per_corrupted / (1.0 + cfg_.good_per_corrupted);
    std::bernoulli_distribution is_good(p_good);
    std::uniform_int_distribution<int> kind(0, 3);
    while (res_.corrupted_frames < cfg_.corrupted_frames) {
      std::deque<Pending> sent;
      std::vector<std::uint8_t> stream;
      for (int k = 0; k < 64 && res_.corrupted_frames < cfg_.corrupted_frames; ++k) {
        if (is_good(g_)) {
          const Pending p = next_good();
          const auto f = good_frame(p);
          stream.insert(stream.end(), f.begin(), f.end());
          sent.push_back(p);
          continue;
        }
        Pending p{static_cast<std::uint8_t>(seq_++), random_link_request(g_)};
        auto f = good_frame(p);
        const int nbits = 8 * static_cast<int>(f.size());
        const int c = kind(g_);
        if (c < 3) {
          // 1, 2 or 3 flipped bits anywhere in the frame, all different (two flips of one bit
          // would give the good frame back)
          int bits[3] = {-1, -1, -1};
          for (int e = 0; e <= c; ++e) {
            int bit;
            do {
              bit = std::uniform_int_distribution<int>(0, nbits - 1)(g_);
            } while (bit == bits[0] || bit == bits[1]);
            bits[e] = bit;
            f[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
          }
        } else {
          // a burst: first and last bit flipped, up to 16 bits long, random bits between
          const int len = std::uniform_int_distribution<int>(2, 16)(g_);
          const int at = std::uniform_int_distribution<int>(0, nbits - len)(g_);
          for (int b = 0; b < len; ++b) {
            const bool flip = b == 0 || b == len - 1 || (g_() & 1u);
            if (flip) f[static_cast<std::size_t>((at + b) / 8)] ^= static_cast<std::uint8_t>(1u << ((at + b) % 8));
          }
        }
        stream.insert(stream.end(), f.begin(), f.end());
        ++res_.corrupted_frames;
      }
      tr_.write(stream);
      std::vector<hl::Frame> got;
      drain(got);
      check(sent, got);
      if (cfg_.progress) cfg_.progress("corrupted frames", res_.corrupted_frames, cfg_.corrupted_frames);
    }
  }

  FaultCampaignConfig cfg_;
  SimBoardTransport tr_;
  hl::FrameParser parser_{hl::kResponsePayloadBytes};
  std::mt19937_64 g_;
  BoardModel model_;
  unsigned seq_ = 0;
  double char_us_ = 0.0;
  FaultCampaignResult res_;
};

}  // namespace

hls::FxRequest random_link_request(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  AllocRequest r;
  for (int i = 0; i < kWheels; ++i) {
    r.kappa[i] = 0.03 * u(g);
    r.fz[i] = 3500.0 + 2000.0 * u(g);
    r.t_prev[i] = 0.0;
  }
  r.mu = 0.55 + 0.3 * u(g);
  r.v = 22.0 + 8.0 * u(g);
  r.mz_ref = 2500.0 * u(g);
  r.tt = 900.0 * u(g);
  return hls::quantise_request<C>(r);
}

FaultCampaignResult run_fault_campaign(const FaultCampaignConfig& cfg) {
  if (cfg.good_per_corrupted <= 0.0) throw std::invalid_argument("good_per_corrupted must be > 0");
  return Campaign(cfg).run();
}

}  // namespace tva::rtl
