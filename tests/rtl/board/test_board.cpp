// test_board.cpp - the board top (rtl/board/tva_board_top) on its pins, through the line model:
// the closed loop over the link equals the C simulation step for step; every good request among
// garbage and corrupted frames is answered exactly once, no corrupted one is; the loop latency;
// the break; deadlines, refusals of stale answers and the long request after a fallback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "alloc/csim_allocator.hpp"
#include "alloc/cycle_model.hpp"
#include "alloc/pso_mpc.hpp"
#include "link/frame.hpp"
#include "link/protocol.hpp"
#include "link/response.hpp"
#include "link/wire.hpp"
#include "report.hpp"
#include "rtl/board_transport.hpp"
#include "rtl/link_faults.hpp"
#include "scenario.hpp"

namespace {

using namespace tva;
namespace hl = tva::hls::link;
using C = hls::FxConfig;

std::vector<std::uint8_t> request_frame(std::uint8_t seq, const hls::FxRequest& q) {
  const auto p = hl::pack_request(q);
  return hl::encode_frame(seq, p);
}

// Full pedal on mu = 0.1 for the whole 15 s over the link: every wheel spins far beyond the
// slip field's range, the wire saturates it as the C simulation's quantisation does, and the
// board answers every period with the C simulation's torques.
TEST(RtlBoard, FullPedalOnIceOverTheLinkEqualsCsimAtEveryStep) {
  const Scenario sc = full_pedal_scenario(0.1);
  hls::CsimAllocator csim;
  const RunResult a = run_with(sc, csim);
  auto link = make_link_allocator(hl::kBaudFast);
  const RunResult b = run_with(sc, *link);
  EXPECT_TRUE(b.aborted.empty()) << b.aborted;
  ASSERT_EQ(static_cast<int>(b.trace.size()), sc.steps());
  EXPECT_GT(b.metrics.max_abs_kappa, kRequestKappaSat);
  const TorqueComparison cmp = compare_torques(a.trace, b.trace);
  EXPECT_FALSE(cmp.length_differs);
  EXPECT_EQ(cmp.steps_mismatched, 0u) << "first mismatch at step " << cmp.first_mismatch;
  EXPECT_EQ(link->stats().answered, link->stats().requests);
  EXPECT_EQ(link->stats().fallbacks(), 0u);
}

TEST(RtlBoard, ClosedLoopOverTheLinkEqualsCsimAtEveryStep) {
  // The first 1.5 s of the mu = 0.3 manoeuvre (150 steps; the whole run of every scenario is in
  // scripts/run.sh's report: "mpc_rtl" in report.json, "link" section).
  Scenario sc = scenario_by_name("dlc_mu0.3_60kmh");
  sc.duration = 1.5;
  hls::CsimAllocator csim;
  const RunResult a = run_with(sc, csim);
  auto link = make_link_allocator(hl::kBaudFast);
  const RunResult b = run_with(sc, *link);
  const TorqueComparison cmp = compare_torques(a.trace, b.trace);
  EXPECT_EQ(cmp.steps_compared, a.trace.size());
  EXPECT_EQ(cmp.steps_mismatched, 0u) << "first mismatch at step " << cmp.first_mismatch;
  const auto& st = link->stats();
  EXPECT_EQ(st.requests, a.trace.size());
  EXPECT_EQ(st.answered, st.requests);
  EXPECT_EQ(st.fallbacks(), 0u);
  EXPECT_EQ(st.stale, 0u);
  // Only the first request carries t_prev (the plant's initial torques; the board holds zeros).
  EXPECT_EQ(st.long_requests, 1u);
  // Latency at 921,600 baud: 30 + 15 characters of 10 bits (first request bit to last response
  // bit) plus the part of the solve that the response's first bytes do not cover: SOF, SEQ and
  // LEN go out while the allocator solves, STATUS after them once the set-up has it
  // (tva_board_top.sv), within one character; deterministic, so min = max for the short
  // requests (the first, long request is kRequestTprevFrameBytes - kRequestFrameBytes = 9
  // characters longer).
  ASSERT_GT(st.latency_count, 0u);
  const double char_us = 1e6 * hl::kBitsPerChar / static_cast<double>(hl::kBaudFast);
  const double frames_us = (hl::kRequestFrameBytes + hl::kResponseFrameBytes) * char_us;
  const double clk_us = 1e6 / static_cast<double>(hl::kBoardClockHz);
  const double solve_us = hls::solve_cycles() * clk_us;
  const double status_end_us =
      std::max(hl::kHeaderBytes * char_us, hls::setup_cycles() * clk_us) + hl::kStatusBytes * char_us;
  const double exposed_us = std::max(0.0, solve_us - status_end_us);
  std::printf("[link] loop latency %.1f us at %ld baud: frames %.1f us + solve %.1f us less the "
              "response's first %d bytes %.1f us\n", st.latency_us_min, static_cast<long>(hl::kBaudFast),
              frames_us, solve_us, hl::kBytesDuringSolve, status_end_us);
  EXPECT_GT(st.latency_us_min, frames_us + exposed_us - char_us);
  EXPECT_LT(st.latency_us_min, frames_us + exposed_us + char_us);
  const int extra_chars = hl::kRequestTprevFrameBytes - hl::kRequestFrameBytes;
  EXPECT_LT(st.latency_us_max, st.latency_us_min + extra_chars * char_us * 1.01 + 1.0);
}

TEST(RtlBoard, FaultCampaignEveryGoodRequestAnsweredNoReplyToCorruptedOnes) {
  // A short campaign (the full one, 1e6 random bytes and 1e5 corrupted frames, is tva_link_faults
  // in scripts/run.sh) at 6,250,000 baud.
  rtl::FaultCampaignConfig cfg;
  cfg.random_bytes = 10'000;
  cfg.corrupted_frames = 800;
  cfg.seed = 3;
  const rtl::FaultCampaignResult r = rtl::run_fault_campaign(cfg);
  EXPECT_EQ(r.random_bytes, cfg.random_bytes);
  EXPECT_EQ(r.corrupted_frames, cfg.corrupted_frames);
  EXPECT_GT(r.good_requests, 150u);
  EXPECT_EQ(r.unanswered, 0u);
  EXPECT_EQ(r.unexpected_replies, 0u);
  EXPECT_EQ(r.torque_mismatches, 0u);
  EXPECT_EQ(r.solved + r.refused, r.good_requests);
  // Back-to-back good requests at this rate arrive while the previous solve's response is still
  // going out: some are refused (explicitly, with their sequence number), none lost.
  EXPECT_GT(r.refused, 0u);
  EXPECT_GT(r.solved, r.refused);
  EXPECT_LE(r.max_abs_torque, hls::kVp.te_max);
  EXPECT_TRUE(r.passed());
}

TEST(RtlBoard, BreakClearsTheBoardLikeAReset) {
  // Two boards: one solves A then (break) B, the other solves B fresh: B's answers are equal.
  std::mt19937_64 g(5);
  const hls::FxRequest qa = rtl::random_link_request(g), qb = rtl::random_link_request(g);
  auto solve_on = [](rtl::SimBoardTransport& tr, std::uint8_t seq, const hls::FxRequest& q) {
    tr.write(request_frame(seq, q));
    hl::FrameParser p(hl::kResponsePayloadBytes);
    for (int k = 0; k < 200; ++k) {
      for (auto b : tr.read(2000.0)) {
        if (auto f = p.push(b)) return *f;
      }
    }
    return hl::Frame{};
  };
  rtl::SimBoardTransport t1(hl::kBaudBringUp), t2(hl::kBaudBringUp);
  const auto a1 = solve_on(t1, 1, qa);
  t1.clear_board();
  const auto b1 = solve_on(t1, 2, qb);
  const auto b2 = solve_on(t2, 2, qb);
  ASSERT_EQ(b1.payload.size(), static_cast<std::size_t>(hl::kResponsePayloadBytes));
  EXPECT_EQ(b1, b2);
  // Without the break the second answer differs (warm start, random lanes, previous command).
  rtl::SimBoardTransport t3(hl::kBaudBringUp);
  solve_on(t3, 1, qa);
  const auto b3 = solve_on(t3, 2, qb);
  EXPECT_NE(b3, b2);
  EXPECT_EQ(a1.seq, 1);
}

TEST(RtlBoard, DeadlineFallsBackToScaAndStaleAnswersAreDropped) {
  // A deadline shorter than the loop: every request times out and falls back to SCA; each late
  // answer arrives during the next exchange with an old sequence number and is dropped; every
  // request after a fallback carries t_prev (long form).
  auto link = std::make_unique<link::LinkAllocator>(
      "mpc_rtl", std::make_unique<rtl::SimBoardTransport>(hl::kBaudFast),
      0.5 * link::nominal_loop_us(hl::kBaudFast));
  Scenario sc = scenario_by_name("dlc_mu0.8_80kmh");
  sc.duration = 0.2;
  const RunResult r = run_with(sc, *link);
  const auto& st = link->stats();
  EXPECT_EQ(st.requests, r.trace.size());
  EXPECT_EQ(st.timeouts, st.requests);
  EXPECT_EQ(st.answered, 0u);
  // Late answers arrive with old sequence numbers (the requests queue up behind each other on
  // the line, so not all of them are answered within the run).
  EXPECT_GT(st.stale, 0u);
  EXPECT_LT(st.stale, st.requests);
  EXPECT_EQ(st.long_requests, st.requests);
  // The fallback torques are SCA's.
  ScaAllocator sca(hls::kVp);
  const RunResult s = run_with(sc, sca);
  EXPECT_EQ(compare_torques(r.trace, s.trace).steps_mismatched, 0u);
}

}  // namespace
