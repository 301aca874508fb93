// board_transport.cpp - see board_transport.hpp.
#include "board_transport.hpp"

#include <stdexcept>

#include "Vtva_board_top.h"
#include "link/protocol.hpp"
#include "rtl_sim.hpp"

namespace tva::rtl {

namespace hl = hls::link;

int baud_switch_for(long long baud) {
  if (baud == hl::kBaudSlow) return 0;
  if (baud == hl::kBaudFast) return 1;
  if (baud == hl::kBaudBringUp) return 2;
  if (baud == hl::kBaudMax) return 3;
  throw std::invalid_argument("board: no baud switch setting for " + std::to_string(baud) +
                              " baud (the board runs 115200, 921600, 3000000 or 6250000)");
}

struct VerilatedBoard::Impl {
  Impl(const std::string& fst) : sim("tva_board_top", fst) {}
  Sim<Vtva_board_top> sim;
};

VerilatedBoard::VerilatedBoard(long long baud, const std::string& fst_path)
    : impl_(std::make_unique<Impl>(fst_path)) {
  auto& s = impl_->sim;
  s->baud_sel_i = static_cast<unsigned char>(baud_switch_for(baud));
  s->uart_rx_i = 1;
  reset();
}

VerilatedBoard::~VerilatedBoard() = default;

void VerilatedBoard::reset() {
  auto& s = impl_->sim;
  s.reset(4);
  // Release of the reset synchroniser and the baud switch's two flops.
  s.ticks(4);
}

bool VerilatedBoard::clock(bool rx_pin) {
  auto& s = impl_->sim;
  s->uart_rx_i = rx_pin ? 1 : 0;
  s.tick();
  return s->uart_tx_o != 0;
}

unsigned VerilatedBoard::leds() const { return impl_->sim.model().led_o; }
bool VerilatedBoard::tx_pin() const { return impl_->sim.model().uart_tx_o != 0; }
std::uint64_t VerilatedBoard::cycles() const { return impl_->sim.cycle(); }

SimBoardTransport::SimBoardTransport(long long baud, link::LineFaults host_to_board,
                                     link::LineFaults board_to_host, const std::string& fst_path)
    : baud_(baud), board_(baud, fst_path), line_(baud, host_to_board, board_to_host) {}

void SimBoardTransport::clock_once() {
  const bool rx = line_.clock(tx_);
  tx_ = board_.clock(rx);
}

void SimBoardTransport::write(std::span<const std::uint8_t> bytes) {
  line_.reset_timestamps();
  last_latency_us_ = -1.0;
  line_.send(bytes);
}

std::vector<std::uint8_t> SimBoardTransport::read(double timeout_us) {
  const auto limit = static_cast<std::uint64_t>(timeout_us * 1e-6 * hl::kBoardClockHz) + 1;
  std::vector<std::uint8_t> got;
  for (std::uint64_t k = 0; k < limit; ++k) {
    clock_once();
    got = line_.take_received();
    if (!got.empty()) break;
  }
  const auto first = line_.first_start_clock();
  const auto last = line_.last_stop_end_clock();
  if (first && last && *last > *first) {
    last_latency_us_ = 1e6 * static_cast<double>(*last - *first) / hl::kBoardClockHz;
  }
  return got;
}

double SimBoardTransport::now_us() const {
  return 1e6 * static_cast<double>(board_.cycles()) / hl::kBoardClockHz;
}

void SimBoardTransport::clear_board() {
  // Finish whatever is on the line first, then drive the break directly on the pin.
  for (int k = 0; k < 1'000'000 && !line_.tx_idle(); ++k) clock_once();
  const int cpb = hl::clocks_per_bit(baud_);
  for (int k = 0; k < 3 * hl::kBitsPerChar * cpb; ++k) tx_ = board_.clock(false);
  for (int k = 0; k < 2 * hl::kBitsPerChar * cpb; ++k) tx_ = board_.clock(true);
  line_.take_received();
}

}  // namespace tva::rtl
