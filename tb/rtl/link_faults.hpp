// link_faults.hpp - the fault campaign on the Verilated board top through the line model: random
// bytes and corrupted request frames among good ones, at the board's fastest baud rate (so that
// the bit-level simulation stays short). Checked: no hang (every good request is answered, solved
// or explicitly refused), no reply to anything but a good request, every solved answer equal to
// the C simulation's (same requests, same board state), torques within +-Te_max.
// Run by tva_link_faults (scripts/run.sh, the full campaign) and tests/rtl/board (a short one).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>

#include "alloc/pso_mpc.hpp"

namespace tva::rtl {

struct FaultCampaignConfig {
  long long baud = 6'250'000;           // a rate of the board's baud switch
  std::uint64_t random_bytes = 1'000'000;  // phase A: random bytes, in bursts between good requests
  std::uint64_t corrupted_frames = 100'000;  // phase B: corrupted request frames
  double good_per_corrupted = 0.25;     // phase B: good requests mixed in, per corrupted frame
  std::uint64_t seed = 1;
  std::function<void(const std::string& phase, std::uint64_t done, std::uint64_t total)> progress;
};

struct FaultCampaignResult {
  std::uint64_t random_bytes = 0;
  std::uint64_t corrupted_frames = 0;   // 1-3 flipped bits or a burst of <= 16 bits (CRC-16 detects all)
  std::uint64_t good_requests = 0;
  std::uint64_t solved = 0;             // answered with torques
  std::uint64_t refused = 0;            // answered with a refusal (arrived during a solve or response)
  std::uint64_t unanswered = 0;         // good requests without an answer (must be 0)
  std::uint64_t unexpected_replies = 0; // replies to no good request (must be 0)
  std::uint64_t torque_mismatches = 0;  // solved answers different from the C simulation (must be 0)
  double max_abs_torque = 0.0;          // [Nm]
  std::uint64_t clocks = 0;             // board clocks simulated
  double wall_s = 0.0;
  bool passed() const {
    return unanswered == 0 && unexpected_replies == 0 && torque_mismatches == 0 &&
           solved + refused == good_requests;
  }
};

FaultCampaignResult run_fault_campaign(const FaultCampaignConfig& cfg);

// A quantised request in the closed loop's ranges (random straight and cornering states, t_prev
// zero): the good requests of the campaign and of the board tests.
hls::FxRequest random_link_request(std::mt19937_64& g);

}  // namespace tva::rtl
