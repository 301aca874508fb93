// link_client.hpp - the host side of the serial protocol behind tva::Allocator: each allocate()
// sends one request frame (hls/link/protocol.hpp) and waits for the response with the same
// sequence number. A request not answered within its deadline, or refused by the board, falls
// back to the SCA allocation for that step and is counted; responses with another sequence number
// (stale answers to an earlier request) are dropped and counted. The request carries t_prev (the
// long form, protocol.hpp) exactly when the plant's previous torques differ from what the board
// is known to hold: after a break the board holds zeros, after an answered solve its answer; after
// a lost or refused answer nothing is known, so the next request is long.
//
// The transport is abstract: SimBoardTransport (tb/rtl/board_transport.hpp) clocks the Verilated
// board through the line model; SerialTransport (serial_port.hpp) talks to a /dev/tty* device or
// a pty served by tva_pty_serve.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "alloc/allocator.hpp"
#include "alloc/basic_allocators.hpp"
#include "link/frame.hpp"

namespace tva::link {

class Transport {
 public:
  virtual ~Transport() = default;
  // Queues bytes for the board.
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  // Returns the bytes received from the board, waiting until at least one arrives or until
  // `timeout_us` of link time has passed (then possibly none).
  virtual std::vector<std::uint8_t> read(double timeout_us) = 0;
  // Link time [us] (simulated board time, or wall time for a real port).
  virtual double now_us() const = 0;
  // Clears the board's state carried between solves (random lanes, warm start, previous
  // command): a break on the line.
  virtual void clear_board() = 0;
  // Pin-level loop latency of the last exchange [us], first request bit to last response bit,
  // when the transport can see the pins (< 0 otherwise).
  virtual double last_latency_us() const { return -1.0; }
};

struct LinkStats {
  std::uint64_t requests = 0;
  std::uint64_t answered = 0;   // solved responses used
  std::uint64_t timeouts = 0;   // no valid response before the deadline (SCA used)
  std::uint64_t refused = 0;    // refusals (SCA used)
  std::uint64_t stale = 0;      // responses with another sequence number, dropped
  std::uint64_t bad_frames = 0; // response windows with a bad CRC or payload
  std::uint64_t long_requests = 0;  // requests that carried t_prev
  double latency_us_min = 0, latency_us_max = 0, latency_us_sum = 0;  // answered exchanges
  std::uint64_t latency_count = 0;
  std::uint64_t fallbacks() const { return timeouts + refused; }
  double latency_us_mean() const {
    return latency_count ? latency_us_sum / static_cast<double>(latency_count) : 0.0;
  }
};

class LinkAllocator final : public Allocator {
 public:
  // deadline_us: link time allowed per request, from its write to the last response byte.
  LinkAllocator(std::string name, std::unique_ptr<Transport> transport, double deadline_us);
  std::string_view name() const override { return name_; }
  AllocResponse allocate(const AllocRequest& r) override;
  // Sends a break (clears the board), forgets partial input.
  void reset() override;

  const LinkStats& stats() const { return stats_; }
  Transport& transport() { return *transport_; }
  // Whether the last allocate() used the board's answer (false: SCA fallback).
  bool last_answered() const { return last_answered_; }

 private:
  std::string name_;
  std::unique_ptr<Transport> transport_;
  double deadline_us_;
  hls::link::FrameParser parser_;
  ScaAllocator fallback_;
  std::uint8_t seq_ = 0;
  bool board_tprev_known_ = true;               // a fresh board holds zeros
  std::array<std::uint64_t, kWheels> board_tprev_{};  // TorqueT raw patterns
  LinkStats stats_;
  bool last_answered_ = false;
};

// Nominal loop time at `baud` [us]: request and response frames of 10-bit characters back to
// back plus one solve at 50 MHz (the deadline is set from it).
double nominal_loop_us(long long baud);

}  // namespace tva::link
