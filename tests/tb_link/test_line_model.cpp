// The virtual RS232 line (tb/link/line_model.hpp): exact waveforms and timing without faults, the
// fault rates against their settings, baud mismatch, the host receiver, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "line_model.hpp"
#include "link_test_util.hpp"
#include "soft_board.hpp"

namespace tva::link {
namespace {

using test::decode_pin;
using test::expect_binomial;
using test::PerfectTx;
using test::random_bytes;
namespace proto = tva::hls::link;
constexpr int kBits = proto::kBitsPerChar;

// Writes the 8N1 waveform of `bytes` into `trace`, character j starting at first_start + j x
// char_clocks, every bit exactly cpb clocks.
void expected_waveform(const std::vector<std::uint8_t>& bytes, std::uint64_t first_start,
                       std::uint64_t char_clocks, int cpb, std::vector<std::uint8_t>& trace) {
  for (std::size_t j = 0; j < bytes.size(); ++j) {
    const std::uint64_t s = first_start + j * char_clocks;
    for (int b = 0; b < kBits; ++b) {
      const bool level = b == 0 ? false : b <= 8 ? ((bytes[j] >> (b - 1)) & 1) != 0 : true;
      for (int p = 0; p < cpb; ++p) {
        const std::uint64_t k = s + static_cast<std::uint64_t>(b * cpb + p);
        if (k < trace.size()) trace[k] = level ? 1 : 0;
      }
    }
  }
}

// Index of the first difference, or -1.
long long first_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  const auto n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return static_cast<long long>(i);
  }
  return a.size() == b.size() ? -1 : static_cast<long long>(n);
}

TEST(LineModel, CleanBytesArriveBitExactWithExactTiming) {
  for (const long long baud : {proto::kBaudSlow, proto::kBaudFast}) {
    for (const int gap : {0, 3}) {
      SCOPED_TRACE("baud " + std::to_string(baud) + ", gap " + std::to_string(gap));
      const int cpb = proto::clocks_per_bit(baud);
      LineFaults f;
      f.idle_bits_between_chars = gap;
      LineModel line(baud, f);
      EXPECT_EQ(line.clocks_per_bit(), cpb);
      const auto burst1 = random_bytes(300, 11);
      const auto burst2 = random_bytes(200, 12);
      const std::uint64_t char_clocks = static_cast<std::uint64_t>((kBits + gap) * cpb);

      std::vector<std::uint8_t> trace;
      EXPECT_TRUE(line.tx_idle());
      line.send(burst1);
      EXPECT_FALSE(line.tx_idle());
      while (!line.tx_idle()) trace.push_back(line.clock(true));
      // Idle from the clock after the last stop bit (and its gap).
      EXPECT_EQ(trace.size(), burst1.size() * char_clocks);
      for (int i = 0; i < 1234; ++i) trace.push_back(line.clock(true));
      const std::uint64_t second = trace.size();
      line.send(burst2);
      while (!line.tx_idle()) trace.push_back(line.clock(true));
      EXPECT_EQ(trace.size(), second + burst2.size() * char_clocks);
      for (int i = 0; i < 100; ++i) trace.push_back(line.clock(true));
      EXPECT_EQ(line.clocks(), trace.size());

      std::vector<std::uint8_t> expected(trace.size(), 1);
      expected_waveform(burst1, 0, char_clocks, cpb, expected);
      expected_waveform(burst2, second, char_clocks, cpb, expected);
      const long long diff = first_difference(trace, expected);
      EXPECT_EQ(diff, -1) << "first differing clock " << diff;

      const auto got = decode_pin(trace, cpb);
      ASSERT_EQ(got.size(), burst1.size() + burst2.size());
      for (std::size_t j = 0; j < got.size(); ++j) {
        const bool in1 = j < burst1.size();
        const std::uint64_t start =
            in1 ? j * char_clocks : second + (j - burst1.size()) * char_clocks;
        ASSERT_EQ(got[j].start, start) << "character " << j;
        ASSERT_EQ(got[j].byte, in1 ? burst1[j] : burst2[j - burst1.size()]) << "character " << j;
        ASSERT_TRUE(got[j].stop_high) << "character " << j;
      }
      const auto st = line.stats().host_to_board;
      EXPECT_EQ(st.chars_sent, got.size());
      EXPECT_EQ(st.bits_sent, got.size() * kBits);
      EXPECT_EQ(st.bits_flipped + st.chars_dropped + st.glitches, 0u);
      EXPECT_EQ(line.first_start_clock(), 0u);
    }
  }
}

// The instruments of the test above can fail: its decoder and waveform comparison catch a bit
// one clock too long and a single wrong clock at a sampling point.
TEST(LineModel, TestInstrumentsCatchBrokenWaveforms) {
  const int cpb = proto::kClocksPerBitFast;
  const auto bytes = random_bytes(40, 3);
  std::vector<std::uint8_t> good(bytes.size() * kBits * cpb + 50, 1);
  expected_waveform(bytes, 0, static_cast<std::uint64_t>(kBits * cpb), cpb, good);
  ASSERT_EQ(decode_pin(good, cpb).size(), bytes.size());

  // Every bit of character 5 one clock longer (the line model with a bit time of cpb + 1 there).
  std::vector<std::uint8_t> slow(good.begin(), good.begin() + 5 * kBits * cpb);
  for (int b = 0; b < kBits; ++b) {
    for (int p = 0; p <= cpb; ++p)
      slow.push_back(good[static_cast<std::size_t>(5 * kBits * cpb + b * cpb)]);
  }
  slow.insert(slow.end(), good.begin() + 6 * kBits * cpb, good.end());
  EXPECT_NE(first_difference(slow, good), -1);
  const auto d = decode_pin(slow, cpb);
  ASSERT_GT(d.size(), 6u);
  EXPECT_NE(d[6].start, static_cast<std::uint64_t>(6 * kBits * cpb)) << "late start not seen";

  // One clock inverted at the mid-bit of data bit 3 of character 7.
  auto flipped = good;
  const std::size_t k = static_cast<std::size_t>(7 * kBits * cpb + 4 * cpb + cpb / 2);
  flipped[k] ^= 1;
  const auto f = decode_pin(flipped, cpb);
  ASSERT_EQ(f.size(), bytes.size());
  EXPECT_EQ(f[7].byte, bytes[7] ^ 0x08);
}

TEST(LineModel, BitErrorRateMatchesSetting) {
  const double p = 0.01;
  const long long baud = proto::kBaudFast;
  const int cpb = proto::clocks_per_bit(baud);
  LineFaults f;
  f.bit_error_rate = p;
  f.seed = 77;
  LineModel line(baud, f);
  const auto bytes = random_bytes(120'000, 5);  // 1.2 x 10^6 bits
  line.send(bytes);
  std::uint64_t flips = 0, start_flips = 0, stop_flips = 0, unsteady = 0;
  const std::uint64_t total = bytes.size() * kBits * static_cast<std::uint64_t>(cpb);
  bool first_level = true;
  for (std::uint64_t k = 0; k < total; ++k) {
    const bool level = line.clock(true);
    const std::uint64_t slot = k / static_cast<std::uint64_t>(cpb);
    const int pos = static_cast<int>(k % static_cast<std::uint64_t>(cpb));
    if (pos == 0) first_level = level;
    if (level != first_level) ++unsteady;  // a bit is inverted for its whole bit time
    if (pos != cpb / 2) continue;
    const std::size_t j = slot / kBits;
    const int b = static_cast<int>(slot % kBits);
    const bool nominal = b == 0 ? false : b <= 8 ? ((bytes[j] >> (b - 1)) & 1) != 0 : true;
    if (level != nominal) {
      ++flips;
      if (b == 0) ++start_flips;
      if (b == kBits - 1) ++stop_flips;
    }
  }
  EXPECT_TRUE(line.tx_idle());
  EXPECT_EQ(unsteady, 0u);
  const auto st = line.stats().host_to_board;
  EXPECT_EQ(st.bits_sent, bytes.size() * kBits);
  EXPECT_EQ(st.bits_flipped, flips);
  expect_binomial(flips, st.bits_sent, p, "bits inverted");
  expect_binomial(start_flips, bytes.size(), p, "start bits inverted");
  expect_binomial(stop_flips, bytes.size(), p, "stop bits inverted");
}

TEST(LineModel, DropRateMatchesSetting) {
  const double p = 0.02;
  const long long baud = proto::kBaudFast;
  const int cpb = proto::clocks_per_bit(baud);
  LineFaults f;
  f.drop_byte_rate = p;
  f.seed = 78;
  LineModel line(baud, f);
  const auto bytes = random_bytes(120'000, 6);
  line.send(bytes);
  const std::uint64_t char_clocks = static_cast<std::uint64_t>(kBits * cpb);
  std::vector<std::uint8_t> trace(char_clocks);
  std::uint64_t dropped = 0, mixed = 0, wrong = 0;
  for (std::size_t j = 0; j < bytes.size(); ++j) {
    for (auto& t : trace) t = line.clock(true) ? 1 : 0;
    // A dropped character leaves its whole time idle; a sent one starts on time.
    if (std::all_of(trace.begin(), trace.end(), [](std::uint8_t v) { return v == 1; })) {
      ++dropped;
      continue;
    }
    const auto d = decode_pin(trace, cpb);
    if (d.size() != 1 || d[0].start != 0 || !d[0].stop_high) {
      ++mixed;
      continue;
    }
    if (d[0].byte != bytes[j]) ++wrong;  // a character sent is the one queued for its time
  }
  EXPECT_EQ(mixed, 0u);
  EXPECT_EQ(wrong, 0u);
  const auto st = line.stats().host_to_board;
  EXPECT_EQ(st.chars_dropped, dropped);
  EXPECT_EQ(st.chars_sent + st.chars_dropped, bytes.size());
  expect_binomial(dropped, bytes.size(), p, "characters dropped");
}

TEST(LineModel, GlitchesAreShorterThanHalfABitAndRejectedByAMidBitReceiver) {
  struct Case {
    long long baud;
    std::uint64_t bit_times;
  };
  for (const Case c : {Case{proto::kBaudFast, 200'000}, Case{proto::kBaudSlow, 40'000}}) {
    SCOPED_TRACE("baud " + std::to_string(c.baud));
    const int cpb = proto::clocks_per_bit(c.baud);
    const double g = 0.05;
    LineFaults f;
    f.glitch_rate = g;
    f.seed = 79;
    LineModel line(c.baud, f);
    UartRxBits board_rx(cpb);
    std::uint64_t pulses = 0, bad_length = 0, misplaced = 0, low_run = 0, low_start = 0;
    int min_len = cpb, max_len = 0, bytes = 0;
    const std::uint64_t total = c.bit_times * static_cast<std::uint64_t>(cpb);
    for (std::uint64_t k = 0; k < total; ++k) {
      const bool level = line.clock(true);
      if (board_rx.clock(level)) ++bytes;
      if (!level) {
        if (low_run++ == 0) low_start = k;
        continue;
      }
      if (low_run == 0) continue;
      ++pulses;
      const int len = static_cast<int>(low_run);
      min_len = std::min(min_len, len);
      max_len = std::max(max_len, len);
      if (len < 1 || len > cpb / 2 - 1) ++bad_length;
      if (low_start % static_cast<std::uint64_t>(cpb) != 0)
        ++misplaced;  // at an idle bit time's start
      low_run = 0;
    }
    const auto st = line.stats().host_to_board;
    EXPECT_EQ(bad_length, 0u) << "pulse lengths seen " << min_len << " .. " << max_len;
    EXPECT_EQ(misplaced, 0u);
    EXPECT_EQ(min_len, 1);
    EXPECT_GE(max_len, (cpb / 2 - 1) * 9 / 10);
    EXPECT_EQ(st.glitches, pulses + (low_run > 0 ? 1 : 0));
    EXPECT_EQ(st.idle_bit_times, c.bit_times + 1);  // + the bit time of the next clock, begun
    expect_binomial(st.glitches, st.idle_bit_times, g, "idle bit times with a glitch");
    EXPECT_EQ(bytes, 0);
    EXPECT_EQ(board_rx.false_starts(), pulses);
  }
}

// With glitches in idle bit times (gaps, dropped characters, a quiet line) a mid-bit receiver
// still gets every character intact: a pulse ends before mid-bit, and a character never starts
// until the pulse is over.
TEST(LineModel, GlitchesBetweenCharactersLeaveCharactersIntact) {
  for (const long long baud : {proto::kBaudSlow, proto::kBaudFast}) {
    SCOPED_TRACE("baud " + std::to_string(baud));
    const int cpb = proto::clocks_per_bit(baud);
    LineFaults f;
    f.glitch_rate = 0.3;
    f.idle_bits_between_chars = 2;
    f.seed = 80;
    LineModel line(baud, f);
    UartRxBits board_rx(cpb);
    const auto bytes = random_bytes(3000, 7);
    std::vector<std::uint8_t> got;
    std::size_t next = 0;
    std::mt19937 gen(8);
    while (got.size() < bytes.size() && line.clocks() < 100'000'000ULL) {
      // Bytes arrive in bursts at random moments, so characters also start on a quiet line.
      if (line.tx_idle() && next < bytes.size() && gen() % 512 == 0) {
        const std::size_t n = std::min<std::size_t>(1 + gen() % 8, bytes.size() - next);
        line.send(std::span<const std::uint8_t>(bytes.data() + next, n));
        next += n;
      }
      if (const auto b = board_rx.clock(line.clock(true))) got.push_back(*b);
    }
    EXPECT_EQ(got, bytes);
    EXPECT_GT(line.stats().host_to_board.glitches, 1000u);
    EXPECT_EQ(board_rx.framing_errors(), 0u);
  }
}

TEST(LineModel, BaudMismatchGivesTheHostBitTimeOverALongStream) {
  struct Case {
    long long baud;
    int chars;
  };
  for (const Case c : {Case{proto::kBaudFast, 20'000}, Case{proto::kBaudSlow, 4'000}}) {
    for (const double e : {+0.03, -0.03}) {
      SCOPED_TRACE("baud " + std::to_string(c.baud) + ", baud_error " + std::to_string(e));
      const int cpb = proto::clocks_per_bit(c.baud);
      const double bit = cpb * (1 + e);
      LineFaults f;
      f.baud_error = e;
      LineModel line(c.baud, f);
      EXPECT_DOUBLE_EQ(line.host_tx_bit_clocks(), bit);
      UartRxBits board_rx(cpb);  // the board's own receiver at its exact bit time
      // 0x55 alternates every bit, the stop bit and the next start bit too: an edge per bit.
      const std::vector<std::uint8_t> bytes(static_cast<std::size_t>(c.chars), 0x55);
      line.send(bytes);
      std::vector<std::uint64_t> edges;
      bool prev = true;
      int decoded_ok = 0;
      while (!line.tx_idle()) {
        const std::uint64_t k = line.clocks();
        const bool level = line.clock(true);
        if (level != prev) edges.push_back(k);
        prev = level;
        if (const auto b = board_rx.clock(level); b && *b == 0x55) ++decoded_ok;
      }
      ASSERT_EQ(edges.size(), static_cast<std::size_t>(c.chars) * kBits);
      double worst = 0;
      for (std::size_t n = 0; n < edges.size(); ++n) {
        const double want = static_cast<double>(edges[0]) + static_cast<double>(n) * bit;
        worst = std::max(worst, std::fabs(static_cast<double>(edges[n]) - want));
      }
      EXPECT_LE(worst, 1.0) << "edges drift from n x " << bit << " clocks";
      // The stream's length: c.chars x 10 bit times, to within one clock.
      EXPECT_NEAR(static_cast<double>(line.clocks()), c.chars * kBits * bit, 1.0);
      EXPECT_EQ(decoded_ok, c.chars) << "a 3 % mismatch is within an 8N1 receiver's tolerance";
    }
  }
}

// Runs a perfect board transmitter into the host receiver and returns what it decoded.
std::vector<std::uint8_t> receive(LineModel& line, PerfectTx& tx, std::uint64_t tail) {
  while (!tx.done()) line.clock(tx.next());
  for (std::uint64_t i = 0; i < tail; ++i) line.clock(tx.next());
  return line.take_received();
}

TEST(LineModel, HostReceiverDecodesAPerfectBoardTransmitter) {
  for (const long long baud : {proto::kBaudSlow, proto::kBaudFast}) {
    for (const double e : {0.0, +0.03, -0.03}) {
      SCOPED_TRACE("baud " + std::to_string(baud) + ", host baud_error " + std::to_string(e));
      const int cpb = proto::clocks_per_bit(baud);
      LineFaults rx;
      rx.baud_error = e;
      LineModel line(baud, {}, rx);
      const auto bytes = random_bytes(2000, 9);
      std::vector<int> gaps(bytes.size());
      std::mt19937 gen(10);
      for (auto& g : gaps) g = static_cast<int>(gen() % 4);  // 0 (back to back) .. 3 idle bits
      PerfectTx tx(cpb, bytes, gaps, 17);
      EXPECT_EQ(receive(line, tx, 4 * static_cast<std::uint64_t>(cpb)), bytes);
      const auto st = line.stats().board_to_host;
      EXPECT_EQ(st.chars_received, bytes.size());
      EXPECT_EQ(st.framing_errors, 0u);
      EXPECT_EQ(st.false_starts, 0u);
      EXPECT_EQ(st.bits_sampled, bytes.size() * kBits);
      EXPECT_FALSE(line.rx_busy());
      // The last stop bit ends 10 host bit times after its start edge.
      ASSERT_TRUE(line.last_stop_end_clock().has_value());
      const double end = static_cast<double>(tx.starts.back()) + kBits * cpb * (1 + e);
      EXPECT_NEAR(static_cast<double>(*line.last_stop_end_clock()), end, 1.0);
    }
  }
}

TEST(LineModel, HostReceiverReportsFramingErrors) {
  const long long baud = proto::kBaudFast;
  const int cpb = proto::clocks_per_bit(baud);
  const auto bytes = random_bytes(30, 12);
  // Character 4: stop bit low over its middle (framing error); character 9: stop bit low only in
  // its first quarter (the mid-bit sample is high: no error); character 15: low all through.
  auto corrupt = [cpb](std::size_t c, int bit, int pos, bool level) {
    if (bit != kBits - 1) return level;
    if (c == 4 && pos > cpb / 4 && pos < 3 * cpb / 4) return false;
    if (c == 9 && pos < cpb / 4) return false;
    if (c == 15) return false;
    return level;
  };
  LineModel line(baud);
  PerfectTx tx(cpb, bytes, std::vector<int>(bytes.size(), 2), 10, corrupt);
  const auto got = receive(line, tx, 3 * static_cast<std::uint64_t>(cpb));
  EXPECT_EQ(got, bytes) << "data bits are intact; a character with a framing error is delivered";
  EXPECT_EQ(line.stats().board_to_host.framing_errors, 2u);

  // A broken board stream: every stop bit low. Each character is flagged.
  LineModel line2(baud);
  PerfectTx bad(
      cpb, bytes, std::vector<int>(bytes.size(), 1), 10,
      [](std::size_t, int bit, int, bool level) { return bit == kBits - 1 ? false : level; });
  receive(line2, bad, 3 * static_cast<std::uint64_t>(cpb));
  EXPECT_EQ(line2.stats().board_to_host.framing_errors, bytes.size());
}

// Board -> host faults act on what the host receiver sees. Characters of 0xFF with idle time
// between them have a single falling edge (the start bit), so every inverted sample has a
// visible, separate effect: a start bit -> false start, a data bit -> a 0 bit in the byte, a stop
// bit -> framing error.
TEST(LineModel, BoardToHostFaultsMatchSettings) {
  const long long baud = proto::kBaudFast;
  const int cpb = proto::clocks_per_bit(baud);
  {
    const double p = 0.01;
    LineFaults rx;
    rx.bit_error_rate = p;
    rx.seed = 81;
    LineModel line(baud, {}, rx);
    const std::size_t n = 100'000;  // 10^6 samples
    PerfectTx tx(cpb, std::vector<std::uint8_t>(n, 0xFF), std::vector<int>(n, 3), 5);
    const auto got = receive(line, tx, 4 * static_cast<std::uint64_t>(cpb));
    const auto st = line.stats().board_to_host;
    std::uint64_t zeros = 0;
    for (const auto b : got) zeros += static_cast<std::uint64_t>(8 - std::popcount(b));
    EXPECT_EQ(st.chars_received + st.false_starts, n);
    EXPECT_EQ(st.bits_sampled, st.chars_received * kBits + st.false_starts);
    EXPECT_EQ(st.bits_flipped, st.false_starts + zeros + st.framing_errors);
    expect_binomial(st.bits_flipped, st.bits_sampled, p, "samples inverted");
    expect_binomial(st.false_starts, n, p, "start bits inverted");
    expect_binomial(st.framing_errors, st.chars_received, p, "stop bits inverted");
  }
  {
    const double p = 0.03;
    LineFaults rx;
    rx.drop_byte_rate = p;
    rx.seed = 82;
    LineModel line(baud, {}, rx);
    const auto bytes = random_bytes(50'000, 13);
    PerfectTx tx(cpb, bytes, std::vector<int>(bytes.size(), 0), 5);
    const auto got = receive(line, tx, 4 * static_cast<std::uint64_t>(cpb));
    const auto st = line.stats().board_to_host;
    EXPECT_EQ(got.size() + st.chars_dropped, bytes.size());
    EXPECT_EQ(st.framing_errors + st.false_starts, 0u);
    expect_binomial(st.chars_dropped, bytes.size(), p, "characters lost");
    std::size_t i = 0;  // the received bytes are the sent ones with some taken out, in order
    for (const auto b : got) {
      while (i < bytes.size() && bytes[i] != b) ++i;
      ASSERT_LT(i++, bytes.size());
    }
  }
  {
    const double g = 0.05;
    LineFaults rx;
    rx.glitch_rate = g;
    rx.seed = 83;
    LineModel line(baud, {}, rx);
    const std::uint64_t bit_times = 200'000;
    for (std::uint64_t k = 0; k < bit_times * static_cast<std::uint64_t>(cpb); ++k)
      line.clock(true);
    const auto st = line.stats().board_to_host;
    EXPECT_TRUE(line.take_received().empty());
    EXPECT_EQ(st.false_starts, st.glitches) << "every glitch is seen and rejected at mid-bit";
    EXPECT_GE(st.idle_bit_times, bit_times * 9 / 10);
    expect_binomial(st.glitches, st.idle_bit_times, g, "receiver idle bit times with a glitch");
  }
}

// Everything random comes from the seeds: the same seeds give the same pins, bytes and counters;
// another seed another run.
std::uint64_t faulty_run_hash(std::uint64_t seed) {
  const long long baud = proto::kBaudFast;
  LineFaults h2b{0.01, 0.02, 0.05, 0.02, 1, seed};
  LineFaults b2h{0.01, 0.02, 0.05, -0.02, 0, seed + 100};
  LineModel line(baud, h2b, b2h);
  EchoBoard board(baud, [](std::uint8_t b) { return static_cast<std::uint8_t>(b + 1); });
  line.send(random_bytes(3000, 14));
  test::Fnv h;
  bool tx = true;
  for (int k = 0; k < 2'000'000; ++k) {
    const bool rx = line.clock(tx);
    tx = board.clock(rx);
    h.add((rx ? 1u : 0u) | (tx ? 2u : 0u));
  }
  for (const auto b : line.take_received()) h.add(b);
  const auto st = line.stats();
  for (const auto v :
       {st.host_to_board.bits_flipped, st.host_to_board.chars_dropped, st.host_to_board.glitches,
        st.board_to_host.bits_flipped, st.board_to_host.chars_dropped, st.board_to_host.glitches,
        st.board_to_host.framing_errors, st.board_to_host.false_starts}) {
    EXPECT_GT(v, 0u) << "every fault is active in this run";
    h.add(v);
  }
  return h.h;
}

TEST(LineModel, DeterministicWithTheSeed) {
  const std::uint64_t a = faulty_run_hash(5);
  EXPECT_EQ(a, faulty_run_hash(5));
  EXPECT_NE(a, faulty_run_hash(6));
}

TEST(LineModel, LatencyTimeStampsSpanFirstRequestBitToLastResponseBit) {
  const long long baud = proto::kBaudFast;
  const int cpb = proto::clocks_per_bit(baud);
  // A board that answers a request frame with a response frame as soon as the request is in.
  struct FrameBoard : PinDevice {
    explicit FrameBoard(int cpb) : rx(cpb), tx(cpb) {}
    bool clock(bool pin) override {
      if (rx.clock(pin) && ++count == proto::kRequestFrameBytes) {
        for (int i = 0; i < proto::kResponseFrameBytes; ++i) tx.push(static_cast<std::uint8_t>(i));
        count = 0;
      }
      return tx.clock();
    }
    UartRxBits rx;
    UartTxBits tx;
    int count = 0;
  } board(cpb);
  LineModel line(baud);
  bool tx = true;
  for (int exchange = 0; exchange < 2; ++exchange) {
    for (int i = 0; i < 777; ++i) tx = board.clock(line.clock(tx));  // quiet line first
    line.reset_timestamps();
    const std::uint64_t sent_at = line.clocks();
    line.send(random_bytes(proto::kRequestFrameBytes, 15));
    std::vector<std::uint8_t> reply;
    while (reply.size() < static_cast<std::size_t>(proto::kResponseFrameBytes)) {
      tx = board.clock(line.clock(tx));
      const auto got = line.take_received();
      reply.insert(reply.end(), got.begin(), got.end());
      ASSERT_LT(line.clocks(), sent_at + 100'000) << "no response";
    }
    ASSERT_TRUE(line.first_start_clock() && line.last_stop_end_clock());
    EXPECT_EQ(*line.first_start_clock(), sent_at);
    // The board samples the last stop bit at mid-bit and starts its reply on that clock; the host
    // sees the board's pin one clock later; then 15 characters of 10 bits.
    const std::uint64_t char_clocks = static_cast<std::uint64_t>(kBits * cpb);
    const std::uint64_t want = (proto::kRequestFrameBytes - 1) * char_clocks +
                               static_cast<std::uint64_t>(cpb / 2 + (kBits - 1) * cpb) + 1 +
                               proto::kResponseFrameBytes * char_clocks;
    EXPECT_EQ(*line.last_stop_end_clock() - *line.first_start_clock(), want);
  }
}

TEST(LineModel, RejectsBadSettingsNamingThem) {
  auto message = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  EXPECT_NE(message([] { LineModel l(0); }).find("baud rate 0"), std::string::npos);
  EXPECT_NE(message([] { LineModel l(-5); }).find("baud rate -5"), std::string::npos);
  EXPECT_NE(message([] { LineModel l(10'000'000); }).find("5 board clocks per bit"),
            std::string::npos);
  EXPECT_NE(message([] { LineModel l(500); }).find("100000 board clocks per bit"),
            std::string::npos);
  LineFaults f;
  f.bit_error_rate = 1.5;
  EXPECT_NE(message([&] { LineModel l(proto::kBaudFast, f); }).find("host_to_board.bit_error_rate"),
            std::string::npos);
  f = {};
  f.glitch_rate = std::nan("");
  EXPECT_NE(
      message([&] { LineModel l(proto::kBaudFast, {}, f); }).find("board_to_host.glitch_rate"),
      std::string::npos);
  f = {};
  f.baud_error = 0.3;
  EXPECT_NE(message([&] { LineModel l(proto::kBaudFast, f); }).find("baud_error"),
            std::string::npos);
  f = {};
  f.idle_bits_between_chars = -1;
  EXPECT_NE(message([&] { LineModel l(proto::kBaudFast, f); }).find("idle_bits_between_chars"),
            std::string::npos);
  f = {};
  f.drop_byte_rate = -0.1;
  EXPECT_NE(message([&] { LineModel l(proto::kBaudFast, f); }).find("drop_byte_rate"),
            std::string::npos);
  EXPECT_NO_THROW(LineModel{proto::kBaudSlow});
}

}  // namespace
}  // namespace tva::link
