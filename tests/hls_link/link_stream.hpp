// link_stream.hpp - random byte streams for the link's framing benches (tests/hls_link and
// tests/rtl/link): good frames mixed with garbage, truncated frames, frames with flipped bits or
// bursts, and frames with a dropped or an inserted byte, with a record of where every good frame
// ends so that a bench can check which frames a decoder must find.
#ifndef TVA_TESTS_HLS_LINK_LINK_STREAM_HPP
#define TVA_TESTS_HLS_LINK_LINK_STREAM_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "link/frame.hpp"
#include "link/protocol.hpp"

namespace tva::test::link {

namespace l = tva::hls::link;

struct GoodFrame {
  std::size_t begin = 0;  // index of its SOF in the stream
  std::size_t end = 0;    // index of its last byte
  l::Frame frame;
};

// A corrupted copy of a good frame (flipped bits or a burst), aligned in the stream: if its SOF
// and LEN survived, the window ending at `end` is a candidate the CRC must reject.
struct CorruptFrame {
  std::size_t end = 0;
  int payload_bytes = 0;
  int flipped_bits = 0;
  bool header_intact = false;
};

// What a stretch of the stream is (for messages).
struct Segment {
  const char* kind;
  std::size_t begin;
  std::size_t end;  // one past the last byte
};

class StreamBuilder {
 public:
  explicit StreamBuilder(std::uint64_t seed) : rng_(seed) {}

  // When set, every frame the builder writes contains kSof only as its first byte, garbage never
  // contains kSof, and a corrupted frame whose SOF survived keeps its LEN: a window can then only
  // be a candidate if it is exactly a frame (good or corrupted) of the decoder's size.
  void set_sof_only_at_frame_start(bool on) { sof_only_at_start_ = on; }

  std::vector<std::uint8_t>& bytes() { return bytes_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  const std::vector<GoodFrame>& good() const { return good_; }
  const std::vector<CorruptFrame>& corrupt() const { return corrupt_; }
  const std::vector<Segment>& segments() const { return segments_; }
  // The segments overlapping bytes [begin, end), as text.
  std::string describe(std::size_t begin, std::size_t end) const {
    std::string t;
    for (const auto& g : segments_) {
      if (g.end > begin && g.begin < end) {
        t += std::string(g.kind) + "[" + std::to_string(g.begin) + "," + std::to_string(g.end) + ") ";
      }
    }
    return t;
  }
  std::mt19937_64& rng() { return rng_; }

  std::uint64_t uniform(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  // A random frame of `payload_bytes` (not written to the stream).
  std::vector<std::uint8_t> random_frame(int payload_bytes, l::Frame* f = nullptr) {
    for (;;) {
      l::Frame fr;
      fr.seq = static_cast<std::uint8_t>(rng_());
      fr.payload.resize(static_cast<std::size_t>(payload_bytes));
      for (auto& b : fr.payload) b = static_cast<std::uint8_t>(rng_());
      std::vector<std::uint8_t> bytes = l::encode_frame(fr.seq, fr.payload);
      if (sof_only_at_start_ && std::count(bytes.begin() + 1, bytes.end(), l::kSof) != 0) continue;
      if (f) *f = fr;
      return bytes;
    }
  }

  void good_frame(int payload_bytes) {
    const Mark m(*this, "good");
    GoodFrame g;
    const std::vector<std::uint8_t> f = random_frame(payload_bytes, &g.frame);
    g.begin = bytes_.size();
    append(f);
    g.end = bytes_.size() - 1;
    good_.push_back(std::move(g));
  }

  // n bytes; biased toward the values that make candidates (kSof and the LEN values in `lens`).
  void garbage(std::size_t n, const std::vector<int>& lens) {
    const Mark m(*this, "garbage");
    for (std::size_t k = 0; k < n; ++k) {
      std::uint8_t b;
      const std::uint64_t r = uniform(16);
      if (r == 0 && !sof_only_at_start_) {
        b = l::kSof;
      } else if (r == 1 && !lens.empty()) {
        b = static_cast<std::uint8_t>(lens[uniform(lens.size())]);
      } else {
        b = static_cast<std::uint8_t>(rng_());
      }
      if (sof_only_at_start_ && b == l::kSof) b = static_cast<std::uint8_t>(b ^ 0x01);
      bytes_.push_back(b);
    }
  }

  // The first t = 1 .. frame_bytes - 1 bytes of a random frame. Its byte t is not kSof: most
  // segments start with kSof, and the truncated frame and that SOF would rebuild the whole frame
  // when its last byte is cut and happens to be kSof (a valid frame on the wire, not an error).
  void truncated(int payload_bytes) {
    const Mark m(*this, "truncated");
    for (;;) {
      const std::vector<std::uint8_t> f = random_frame(payload_bytes);
      const std::size_t t = 1 + uniform(f.size() - 1);
      if (f[t] == l::kSof) continue;
      append(std::vector<std::uint8_t>(f.begin(), f.begin() + static_cast<long>(t)));
      return;
    }
  }

  // A frame with 1..3 bits flipped anywhere (SOF and LEN included).
  void flipped(int payload_bytes, int flips) { corrupted(payload_bytes, flips, 0); }
  // A frame with a burst of `burst_bits` (2..16: first and last bit flipped, the bits between at
  // random) anywhere in the CRC-covered bytes.
  void burst(int payload_bytes, int burst_bits) { corrupted(payload_bytes, 0, burst_bits); }

  // A frame with one byte (not its SOF) dropped, or one random byte inserted after its SOF.
  // Excluded, because they leave the intact frame on the wire: dropping from a frame whose last
  // byte is kSof (the next segment's SOF can take its place), and inserting kSof right after the
  // SOF or a byte equal to the one it is inserted before (the same bytes with a duplicate).
  void dropped(int payload_bytes) {
    const Mark m(*this, "dropped");
    for (;;) {
      std::vector<std::uint8_t> f = random_frame(payload_bytes);
      if (f.back() == l::kSof) continue;
      f.erase(f.begin() + 1 + static_cast<long>(uniform(f.size() - 1)));
      append(f);
      return;
    }
  }
  void inserted(int payload_bytes) {
    const Mark m(*this, "inserted");
    std::vector<std::uint8_t> f = random_frame(payload_bytes);
    const std::size_t at = 1 + uniform(f.size() - 1);
    std::uint8_t b = static_cast<std::uint8_t>(rng_());
    while (b == l::kSof || b == f[at]) b = static_cast<std::uint8_t>(b + 1);
    f.insert(f.begin() + static_cast<long>(at), b);
    append(f);
  }

 private:
  // Records the bytes a writer appended as one segment.
  struct Mark {
    Mark(StreamBuilder& s, const char* kind) : s_(s), kind_(kind), begin_(s.bytes_.size()) {}
    ~Mark() { s_.segments_.push_back({kind_, begin_, s_.bytes_.size()}); }
    StreamBuilder& s_;
    const char* kind_;
    std::size_t begin_;
  };

  void append(const std::vector<std::uint8_t>& f) { bytes_.insert(bytes_.end(), f.begin(), f.end()); }

  void corrupted(int payload_bytes, int flips, int burst_bits) {
    const Mark m(*this, burst_bits > 0 ? "burst" : "flipped");
    for (;;) {
      std::vector<std::uint8_t> f = random_frame(payload_bytes);
      const int nbits = static_cast<int>(8 * f.size());
      std::vector<int> bits;
      if (burst_bits > 0) {
        // Inside bytes 1.. (the CRC span): a burst is then an error the CRC must catch.
        const int lo = 8, span = nbits - 8;
        const int start = lo + static_cast<int>(uniform(static_cast<std::uint64_t>(span - burst_bits + 1)));
        bits.push_back(start);
        for (int k = 1; k + 1 < burst_bits; ++k) {
          if (rng_() & 1u) bits.push_back(start + k);
        }
        bits.push_back(start + burst_bits - 1);
      } else {
        while (static_cast<int>(bits.size()) < flips) {
          const int b = static_cast<int>(uniform(static_cast<std::uint64_t>(nbits)));
          if (std::find(bits.begin(), bits.end(), b) == bits.end()) bits.push_back(b);
        }
      }
      for (const int b : bits) f[static_cast<std::size_t>(b / 8)] ^= static_cast<std::uint8_t>(1u << (b % 8));
      // Strict mode: no SOF inside, and a surviving SOF keeps its LEN (a changed LEN would make
      // the frame a candidate for a decoder of another size, whose window reaches into the next
      // segment).
      if (sof_only_at_start_ && (std::count(f.begin() + 1, f.end(), l::kSof) != 0 ||
                                 (f[l::kSofIndex] == l::kSof && f[l::kLenIndex] != payload_bytes))) {
        continue;
      }
      CorruptFrame c;
      c.payload_bytes = payload_bytes;
      c.flipped_bits = static_cast<int>(bits.size());
      c.header_intact = f[l::kSofIndex] == l::kSof && f[l::kLenIndex] == payload_bytes;
      append(f);
      c.end = bytes_.size() - 1;
      corrupt_.push_back(c);
      return;
    }
  }

  std::mt19937_64 rng_;
  bool sof_only_at_start_ = false;
  std::vector<std::uint8_t> bytes_;
  std::vector<GoodFrame> good_;
  std::vector<CorruptFrame> corrupt_;
  std::vector<Segment> segments_;
};

// A random mix of every segment kind for decoders of the payload sizes in `sizes` (the first is
// the size whose frames the bench counts; frames of the others are traffic too). `frames` good
// frames of sizes[0] are written, with the other segments in between.
inline void random_mix(StreamBuilder& s, const std::vector<int>& sizes, int frames,
                       bool with_misaligned = true) {
  const int n = static_cast<int>(sizes.size());
  for (int k = 0; k < frames; ++k) {
    s.good_frame(sizes[0]);
    const int p = sizes[s.uniform(static_cast<std::uint64_t>(n))];
    switch (s.uniform(with_misaligned ? 12 : 7)) {
      case 0:
      case 1: break;                                      // back to back
      case 2: s.good_frame(p); break;                     // another size's frame
      case 3: s.garbage(s.uniform(40), sizes); break;
      case 4: s.flipped(p, 1 + static_cast<int>(s.uniform(3))); break;
      case 5: s.burst(p, 2 + static_cast<int>(s.uniform(15))); break;
      case 6: s.flipped(sizes[0], 1 + static_cast<int>(s.uniform(3))); break;
      case 7: s.truncated(p); break;
      case 8: s.dropped(p); break;
      case 9: s.inserted(p); break;
      case 10: s.garbage(1 + s.uniform(3), sizes); break;
      default: s.truncated(sizes[0]); break;
    }
  }
}

}  // namespace tva::test::link

#endif  // TVA_TESTS_HLS_LINK_LINK_STREAM_HPP
