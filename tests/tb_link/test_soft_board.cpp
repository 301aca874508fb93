// The software board (tb/link/soft_board.hpp): its transmitter's waveform, its receiver, the echo
// board through the line model.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "line_model.hpp"
#include "link_test_util.hpp"
#include "soft_board.hpp"

namespace tva::link {
namespace {

using test::decode_pin;
using test::PerfectTx;
using test::random_bytes;
namespace proto = tva::hls::link;
constexpr int kBits = proto::kBitsPerChar;

TEST(SoftUart, TransmitterSendsBackToBackAtItsBitTime) {
  for (const int cpb :
       {proto::kClocksPerBitFast, proto::kClocksPerBitSlow, proto::kMinClocksPerBit}) {
    SCOPED_TRACE("clocks per bit " + std::to_string(cpb));
    UartTxBits tx(cpb);
    const auto bytes = random_bytes(100, 21);
    for (const auto b : bytes) tx.push(b);
    EXPECT_TRUE(tx.busy());
    std::vector<std::uint8_t> trace;
    while (tx.busy()) trace.push_back(tx.clock() ? 1 : 0);
    ASSERT_EQ(trace.size(), bytes.size() * kBits * static_cast<std::size_t>(cpb));
    for (int i = 0; i < 3 * cpb; ++i) trace.push_back(tx.clock() ? 1 : 0);  // idle high after
    const auto d = decode_pin(trace, cpb);
    ASSERT_EQ(d.size(), bytes.size());
    for (std::size_t j = 0; j < d.size(); ++j) {
      EXPECT_EQ(d[j].start, j * kBits * static_cast<std::size_t>(cpb));
      EXPECT_EQ(d[j].byte, bytes[j]);
      EXPECT_TRUE(d[j].stop_high);
    }
    for (std::size_t k = trace.size() - 3 * static_cast<std::size_t>(cpb); k < trace.size(); ++k) {
      EXPECT_EQ(trace[k], 1);
    }
  }
}

TEST(SoftUart, ReceiverDecodesFlagsFramingErrorsAndRejectsGlitches) {
  const int cpb = proto::kClocksPerBitFast;
  const auto bytes = random_bytes(64, 22);
  // Stop bit of character 3 low (framing error, not delivered); a glitch of cpb/2 - 1 clocks in
  // the gap after character 6 (rejected at mid-bit).
  PerfectTx tx(cpb, bytes, std::vector<int>(bytes.size(), 2), 7,
               [cpb](std::size_t c, int bit, int pos, bool level) {
                 if (c == 3 && bit == kBits - 1) return false;
                 if (c == 6 && bit == kBits && pos < cpb / 2 - 1) return false;
                 return level;
               });
  UartRxBits rx(cpb);
  std::vector<std::uint8_t> got;
  while (!tx.done()) {
    if (const auto b = rx.clock(tx.next())) got.push_back(*b);
  }
  for (int i = 0; i < 2 * cpb; ++i) rx.clock(true);
  auto want = bytes;
  want.erase(want.begin() + 3);
  EXPECT_EQ(got, want);
  EXPECT_EQ(rx.framing_errors(), 1u);
  EXPECT_EQ(rx.false_starts(), 1u);
  EXPECT_FALSE(rx.busy());
  EXPECT_THROW(UartRxBits(proto::kMinClocksPerBit - 1), std::invalid_argument);
  EXPECT_THROW(UartTxBits(proto::kMinClocksPerBit - 1), std::invalid_argument);
}

TEST(EchoBoard, AnswersWithItsTransformationAfterItsDelay) {
  const long long baud = proto::kBaudFast;
  const int cpb = proto::clocks_per_bit(baud);
  const auto bytes = random_bytes(200, 23);
  std::vector<std::uint64_t> first_edge;
  for (const std::uint64_t delay : {std::uint64_t{0}, std::uint64_t{5000}}) {
    SCOPED_TRACE("delay " + std::to_string(delay));
    EchoBoard board(
        baud, [](std::uint8_t b) { return static_cast<std::uint8_t>(b ^ 0x5A); }, delay);
    LineModel line(baud);
    line.send(bytes);
    std::vector<std::uint8_t> got;
    bool tx = true, prev = true;
    std::uint64_t edge = 0;
    while (got.size() < bytes.size() && line.clocks() < 10'000'000) {
      tx = board.clock(line.clock(tx));
      if (prev && !tx && edge == 0) edge = board.clocks();
      prev = tx;
      const auto r = line.take_received();
      got.insert(got.end(), r.begin(), r.end());
    }
    ASSERT_EQ(got.size(), bytes.size());
    for (std::size_t j = 0; j < bytes.size(); ++j) EXPECT_EQ(got[j], bytes[j] ^ 0x5A) << j;
    EXPECT_EQ(board.bytes_received(), bytes.size());
    EXPECT_EQ(board.framing_errors(), 0u);
    // The first reply starts on the clock the first stop bit is sampled, plus the delay.
    EXPECT_EQ(edge, static_cast<std::uint64_t>(cpb / 2 + (kBits - 1) * cpb) + 1 + delay);
    first_edge.push_back(edge);
    for (int i = 0; i < 20 * kBits * cpb; ++i) tx = board.clock(line.clock(tx));
    EXPECT_FALSE(board.busy());
  }
  EXPECT_THROW(EchoBoard(0), std::invalid_argument);
}

}  // namespace
}  // namespace tva::link
