// test_uart_tx.cpp - the transmitter model (hls/uart/uart_tx.hpp) against an independent
// reference of the 8N1 waveform (TxReference: each bit exactly T cycles, start bit in the edge
// that takes the byte, ready in the stop bit's last cycle, back to back without gap), reset in
// the middle of a character, and the model transmitter feeding the model receiver (loopback).
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "link/protocol.hpp"
#include "uart/uart_rx.hpp"
#include "uart/uart_tx.hpp"
#include "uart_scenarios.hpp"

namespace {

namespace hu = tva::hls::uart;
namespace l = tva::hls::link;
using namespace tva::test::uart;

constexpr int kSlow = l::kClocksPerBitSlow;
constexpr int kFast = l::kClocksPerBitFast;
constexpr int kMin = l::kMinClocksPerBit;

TEST(UartTxModel, WaveformMatchesTheReferenceEveryCycle) {
  for (int t : {kMin, 9, kFast, kSlow}) {
    hu::UartTx tx(t);
    TxReference ref(t);
    TxSource src(static_cast<std::uint64_t>(t));
    EXPECT_EQ(tx.out(), (TxOut{true, true})) << "idle after construction";
    const long long cycles = 1'000'000;
    for (long long c = 0; c < cycles; ++c) {
      const TxIn in = src.next(tx.out().ready);
      const TxOut want = ref.clock(in);
      const TxOut got = tx.clock(in);
      ASSERT_EQ(got, want) << "T=" << t << " edge " << c << ": tx " << got.tx << " ready "
                           << got.ready << ", expected tx " << want.tx << " ready " << want.ready;
    }
    EXPECT_GT(ref.taken().size(), static_cast<std::size_t>(cycles / (hu::kCharBits * t) / 2));
  }
}

TEST(UartTxModel, HeldValidSendsBackToBackWithoutGap) {
  for (int t : {kMin, kFast, kSlow}) {
    hu::UartTx tx(t);
    const std::vector<std::uint8_t> bytes{0x00, 0xff, 0xa5, 0x5a, 0x01, 0x80};
    std::vector<bool> line;
    std::size_t next = 0;
    while (line.size() < bytes.size() * hu::kCharBits * static_cast<std::size_t>(t)) {
      const bool ready = tx.out().ready;
      const TxIn in{next < bytes.size(), next < bytes.size() ? bytes[next] : std::uint8_t{0}};
      if (in.valid && ready) ++next;
      line.push_back(tx.clock(in).tx);
    }
    // The line is exactly the concatenation of the characters' bits, T cycles each.
    std::size_t k = 0;
    for (std::uint8_t b : bytes) {
      for (bool level : UartLine::char_bits(b)) {
        for (int c = 0; c < t; ++c, ++k) ASSERT_EQ(line[k], level) << "T=" << t << " cycle " << k;
      }
    }
    EXPECT_TRUE(tx.out().tx);
  }
}

TEST(UartTxModel, ResetMidCharacterReturnsTheLineHigh) {
  for (int t : {kMin, kFast, kSlow}) {
    for (int cut = 1; cut < hu::kCharBits * t; cut += t / 3 + 1) {
      hu::UartTx tx(t);
      TxReference ref(t);
      tx.clock(TxIn{true, 0x00});
      for (int c = 1; c < cut; ++c) tx.clock(TxIn{false, 0});
      tx.reset();
      ASSERT_EQ(tx.out(), (TxOut{true, true})) << "T=" << t << " cut " << cut;
      // The next byte is sent in full, from the edge that takes it.
      ref.reset();
      for (int c = 0; c < 2 * hu::kCharBits * t; ++c) {
        const TxIn in{c < 3, 0x3c};
        ASSERT_EQ(tx.clock(in), ref.clock(in)) << "T=" << t << " cut " << cut << " edge " << c;
      }
    }
  }
}

TEST(UartTxModel, LoopbackIntoTheReceiver) {
  // Transmitter -> receiver (a wire: rx_i before edge c is tx_o after edge c - 1): every byte
  // arrives, at edge E + 3 + 9 T + floor(T/2) after the edge E that took it.
  for (int t : {kMin, kFast, kSlow}) {
    hu::UartTx tx(t);
    hu::UartRx rx(t);
    TxSource src(77 + static_cast<std::uint64_t>(t));
    std::vector<std::uint8_t> sent, got;
    std::vector<long long> take_edges, valid_edges;
    bool wire = true;
    const long long cycles = 1'000'000;
    for (long long c = 0; c < cycles; ++c) {
      const TxIn in = src.next(tx.out().ready);
      if (in.valid && tx.out().ready) {
        sent.push_back(in.data);
        take_edges.push_back(c);
      }
      const hu::RxOut ro = rx.clock(hu::RxIn{wire});
      wire = tx.clock(in).tx;
      if (ro.valid) {
        got.push_back(ro.data);
        valid_edges.push_back(c);
      }
      ASSERT_FALSE(ro.frame_err) << "T=" << t << " edge " << c;
      ASSERT_FALSE(ro.brk) << "T=" << t << " edge " << c;
    }
    ASSERT_GE(sent.size(), got.size());
    ASSERT_LE(sent.size() - got.size(), 1u) << "T=" << t;  // the last one may be in flight
    sent.resize(got.size());
    EXPECT_EQ(got, sent) << "T=" << t;
    for (std::size_t k = 0; k < got.size(); ++k) {
      ASSERT_EQ(valid_edges[k], valid_edge(take_edges[k] + 1, t)) << "T=" << t << " byte " << k;
    }
    EXPECT_GT(got.size(), static_cast<std::size_t>(cycles / (hu::kCharBits * t) / 2));
  }
}

TEST(UartTxModel, RejectsSettingsOutsideThePort) {
  EXPECT_THROW(hu::UartTx(kMin - 1), std::invalid_argument);
  EXPECT_THROW(hu::UartTx(1 << l::kClocksPerBitWidth), std::invalid_argument);
  EXPECT_NO_THROW(hu::UartTx((1 << l::kClocksPerBitWidth) - 1));
}

}  // namespace
