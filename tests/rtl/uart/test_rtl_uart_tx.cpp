// test_rtl_uart_tx.cpp - tva_uart_tx against hls/uart UartTx at every output after every edge
// (>= 10^6 cycles of random offers, held valid and resets per setting), the RTL's waveform against
// the independent reference (TxReference), and the loopback tva_uart_tx -> tva_uart_rx at every
// setting with both RTL units in lockstep with their models.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "link/protocol.hpp"
#include "uart/uart_rx.hpp"
#include "uart/uart_tx.hpp"
#include "uart_lockstep.hpp"
#include "uart_scenarios.hpp"

namespace {

namespace hu = tva::hls::uart;
namespace l = tva::hls::link;
using namespace tva::test::uart;

constexpr int kSlow = l::kClocksPerBitSlow;
constexpr int kFast = l::kClocksPerBitFast;
constexpr int kMin = l::kMinClocksPerBit;
constexpr long long kCycles = 1'200'000;

class RtlUartSetting : public ::testing::TestWithParam<int> {};

TEST_P(RtlUartSetting, TxEqualsModelAndReferenceAtEveryEdge) {
  const int t = GetParam();
  TxLockstep dut(t, "uart_tx_" + std::to_string(t));
  TxReference ref(t);
  TxSource src(300 + static_cast<std::uint64_t>(t));
  std::mt19937_64 rng(t);
  long long resets = 0;
  for (long long c = 0; c < kCycles; ++c) {
    if ((rng() & 0x1ffff) == 0) {
      dut.reset();
      ref.reset();
      ++resets;
    }
    const hu::TxIn in = src.next(dut.out().ready);
    const hu::TxOut want = ref.clock(in);
    const hu::TxOut got = dut.clock(in);
    ASSERT_EQ(dut.mismatch(), "") << "T=" << t;
    ASSERT_EQ(got, want) << "T=" << t << " edge " << c << " (against the reference)";
  }
  std::printf("[rtl uart tx] T=%d: %lld cycles, %zu bytes sent, %lld resets\n", t, kCycles,
              ref.taken().size(), resets);
  EXPECT_GT(ref.taken().size(), static_cast<std::size_t>(kCycles / (hu::kCharBits * t) / 2));
  EXPECT_GT(resets, 0);
}

TEST_P(RtlUartSetting, LoopbackTxIntoRxDeliversEveryByte) {
  // tx_o -> rx_i as a wire (rx_i before edge c = tx_o after edge c - 1); both units compared
  // with their models at every edge; every byte arrives, at edge E + 3 + 9 T + T/2.
  const int t = GetParam();
  TxLockstep tx(t, "uart_loop_tx_" + std::to_string(t));
  RxLockstep<> rx(t, "uart_loop_rx_" + std::to_string(t));
  TxSource src(400 + static_cast<std::uint64_t>(t));
  std::vector<std::uint8_t> sent, got;
  std::vector<long long> take_edges, valid_edges;
  bool wire = true;
  for (long long c = 0; c < kCycles; ++c) {
    const hu::TxIn in = src.next(tx.out().ready);
    if (in.valid && tx.out().ready) {
      sent.push_back(in.data);
      take_edges.push_back(c);
    }
    const hu::RxOut o = rx.clock(hu::RxIn{wire});
    wire = tx.clock(in).tx;
    ASSERT_EQ(tx.mismatch(), "") << "T=" << t;
    ASSERT_EQ(rx.mismatch(), "") << "T=" << t;
    if (o.valid) {
      got.push_back(o.data);
      valid_edges.push_back(c);
    }
    ASSERT_FALSE(o.frame_err || o.brk) << "T=" << t << " edge " << c;
  }
  ASSERT_LE(sent.size() - got.size(), 1u);
  sent.resize(got.size());
  EXPECT_EQ(got, sent);
  for (std::size_t k = 0; k < got.size(); ++k) {
    ASSERT_EQ(valid_edges[k], valid_edge(take_edges[k] + 1, t)) << "T=" << t << " byte " << k;
  }
  std::printf("[rtl uart loopback] T=%d: %lld cycles, %zu bytes\n", t, kCycles, got.size());
  EXPECT_GT(got.size(), static_cast<std::size_t>(kCycles / (hu::kCharBits * t) / 2));
}

INSTANTIATE_TEST_SUITE_P(UartSettings, RtlUartSetting, ::testing::Values(kSlow, kFast, kMin),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return i.param == kSlow ? std::string("Slow434")
                                  : i.param == kFast ? std::string("Fast54")
                                                     : std::string("Min8");
                         });

TEST(RtlUartTx, ResetMidCharacterReturnsTheLineHigh) {
  for (int t : {kMin, kFast, kSlow}) {
    for (int cut = 1; cut < hu::kCharBits * t; cut += t / 2 + 1) {
      TxLockstep dut(t, "uart_tx_cut");
      dut.clock(hu::TxIn{true, 0x00});
      for (int c = 1; c < cut; ++c) dut.clock(hu::TxIn{false, 0});
      dut.reset();
      ASSERT_EQ(dut.out(), (hu::TxOut{true, true})) << "T=" << t << " cut " << cut;
      TxReference ref(t);
      for (int c = 0; c < 2 * hu::kCharBits * t; ++c) {
        const hu::TxIn in{c < 3, 0xc3};
        ASSERT_EQ(dut.clock(in), ref.clock(in)) << "T=" << t << " cut " << cut << " edge " << c;
      }
      ASSERT_EQ(dut.mismatch(), "");
    }
  }
}

}  // namespace
