// uart_lockstep.hpp - the Verilated UART clocked in lockstep with its C++ model: every clock()
// drives the same inputs into both, takes one rising edge and compares every output of the RTL
// with the model's. The first difference is kept (edge, output, both values); the RTL's outputs
// are returned, so the scenarios of tests/hls_uart/uart_scenarios.hpp check the RTL's behaviour
// while the comparison checks it against the model.
//
// reset() is an rst_ni pulse between two edges (asynchronous assert and release, no edge while
// low); clock_in_reset() takes an edge with rst_ni held low. Both compare the outputs too.
#ifndef TVA_TESTS_RTL_UART_UART_LOCKSTEP_HPP
#define TVA_TESTS_RTL_UART_UART_LOCKSTEP_HPP

#include <cstdint>
#include <sstream>
#include <string>

#include "Vtva_uart_rx.h"
#include "Vtva_uart_tx.h"
#include "rtl_sim.hpp"
#include "uart/uart_rx.hpp"
#include "uart/uart_tx.hpp"

namespace tva::test::uart {

namespace hu = tva::hls::uart;

template <class Model = hu::UartRx>
class RxLockstep {
 public:
  RxLockstep(int clks_per_bit, const std::string& name) : sim_(name), model_(clks_per_bit) {
    sim_->clks_per_bit_i = static_cast<std::uint16_t>(clks_per_bit);
    sim_->rx_i = 1;
    sim_->rst_ni = 0;
    sim_->eval();
    model_.reset();
    sim_.tick();
    sim_->rst_ni = 1;
    sim_->eval();
    compare("after the initial reset");
  }

  hu::RxOut clock(const hu::RxIn& in) {
    sim_->rx_i = in.rx ? 1 : 0;
    sim_.tick();
    model_.clock(in);
    ++edges_;
    compare("edge");
    return rtl();
  }
  void reset() {
    sim_->rst_ni = 0;
    sim_->eval();
    model_.reset();
    compare("during reset");
    sim_->rst_ni = 1;
    sim_->eval();
    compare("after reset");
  }
  hu::RxOut clock_in_reset(const hu::RxIn& in) {
    sim_->rst_ni = 0;
    sim_->rx_i = in.rx ? 1 : 0;
    sim_.tick();
    model_.reset();
    ++edges_;
    compare("edge in reset");
    sim_->rst_ni = 1;
    sim_->eval();
    return rtl();
  }
  // Drives the RTL's clks_per_bit_i with another value than the model's (a broken bench input).
  void set_rtl_clocks_per_bit(int t) { sim_->clks_per_bit_i = static_cast<std::uint16_t>(t); }
  hu::RxOut out() { return rtl(); }
  hu::RxOut rtl() {
    hu::RxOut o;
    o.valid = sim_->valid_o != 0;
    o.data = static_cast<std::uint8_t>(sim_->data_o);
    o.frame_err = sim_->frame_err_o != 0;
    o.brk = sim_->break_o != 0;
    o.idle = sim_->idle_o != 0;
    return o;
  }

  const std::string& mismatch() const { return first_; }
  long long compared() const { return compared_; }
  long long edges() const { return edges_; }

 private:
  void compare(const char* when) {
    const hu::RxOut r = rtl();
    const hu::RxOut m = model_.out();
    ++compared_;
    if (!first_.empty() || r == m) return;
    std::ostringstream s;
    s << when << " " << edges_ << ":";
    if (r.valid != m.valid) s << " valid_o rtl " << r.valid << " model " << m.valid;
    if (r.data != m.data) s << " data_o rtl " << int{r.data} << " model " << int{m.data};
    if (r.frame_err != m.frame_err) s << " frame_err_o rtl " << r.frame_err << " model " << m.frame_err;
    if (r.brk != m.brk) s << " break_o rtl " << r.brk << " model " << m.brk;
    if (r.idle != m.idle) s << " idle_o rtl " << r.idle << " model " << m.idle;
    first_ = s.str();
  }

  tva::rtl::Sim<Vtva_uart_rx> sim_;
  Model model_;
  std::string first_;
  long long compared_ = 0;
  long long edges_ = 0;
};

class TxLockstep {
 public:
  TxLockstep(int clks_per_bit, const std::string& name) : sim_(name), model_(clks_per_bit) {
    sim_->clks_per_bit_i = static_cast<std::uint16_t>(clks_per_bit);
    sim_->valid_i = 0;
    sim_->data_i = 0;
    sim_->rst_ni = 0;
    sim_->eval();
    model_.reset();
    sim_.tick();
    sim_->rst_ni = 1;
    sim_->eval();
    compare("after the initial reset");
  }

  hu::TxOut clock(const hu::TxIn& in) {
    sim_->valid_i = in.valid ? 1 : 0;
    sim_->data_i = in.data;
    sim_.tick();
    model_.clock(in);
    ++edges_;
    compare("edge");
    return rtl();
  }
  void reset() {
    sim_->rst_ni = 0;
    sim_->eval();
    model_.reset();
    compare("during reset");
    sim_->rst_ni = 1;
    sim_->eval();
    compare("after reset");
  }
  hu::TxOut out() { return rtl(); }
  hu::TxOut rtl() { return hu::TxOut{sim_->ready_o != 0, sim_->tx_o != 0}; }

  const std::string& mismatch() const { return first_; }
  long long compared() const { return compared_; }

 private:
  void compare(const char* when) {
    const hu::TxOut r = rtl();
    const hu::TxOut m = model_.out();
    ++compared_;
    if (!first_.empty() || r == m) return;
    std::ostringstream s;
    s << when << " " << edges_ << ":";
    if (r.ready != m.ready) s << " ready_o rtl " << r.ready << " model " << m.ready;
    if (r.tx != m.tx) s << " tx_o rtl " << r.tx << " model " << m.tx;
    first_ = s.str();
  }

  tva::rtl::Sim<Vtva_uart_tx> sim_;
  hu::UartTx model_;
  std::string first_;
  long long compared_ = 0;
  long long edges_ = 0;
};

}  // namespace tva::test::uart

#endif  // TVA_TESTS_RTL_UART_UART_LOCKSTEP_HPP
