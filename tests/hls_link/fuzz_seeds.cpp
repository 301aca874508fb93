// fuzz_seeds.cpp - tva_link_fuzz_seeds: writes the seed corpus of the libFuzzer target
// fuzz_frame_parser (fuzz_frame_parser.cpp explains the input format: two control bytes, then
// the byte stream) and a list file for libFuzzer's -seed_inputs=@<list>. Run at build time.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "link/frame.hpp"
#include "link/response.hpp"

namespace {

namespace l = tva::hls::link;
using Bytes = std::vector<std::uint8_t>;

void usage(std::ostream& os) {
  os << "usage: tva_link_fuzz_seeds --out DIR\n"
        "Writes the seed corpus of fuzz_frame_parser into DIR (created if missing): seed_*.bin,\n"
        "and DIR/seeds.txt, the comma-separated list for libFuzzer's -seed_inputs=@DIR/seeds.txt.\n"
        "Each seed is two control bytes (byte 0: third parser's payload size = 1 + b0 % 64;\n"
        "byte 1: flush period, 0 = never) followed by a byte stream of link frames.\n"
        "  --out DIR   output folder (required)\n"
        "  --help      this text\n";
}

Bytes frame(std::uint8_t seq, int n, std::uint8_t fill) {
  Bytes p(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) p[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(fill + 17 * k);
  return l::encode_frame(seq, p);
}

Bytes response_frame(std::uint8_t seq, std::uint8_t status_byte, std::uint8_t fill) {
  Bytes p(l::kResponsePayloadBytes, fill);
  p[0] = status_byte;
  return l::encode_frame(seq, p);
}

void append(Bytes& a, const Bytes& b) { a.insert(a.end(), b.begin(), b.end()); }

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(std::cout);
      return 0;
    }
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a.rfind("--out=", 0) == 0) {
      out = a.substr(6);
    } else {
      std::cerr << "tva_link_fuzz_seeds: unknown or incomplete argument '" << a << "'\n";
      usage(std::cerr);
      return 2;
    }
  }
  if (out.empty()) {
    std::cerr << "tva_link_fuzz_seeds: --out DIR is required\n";
    usage(std::cerr);
    return 2;
  }
  std::vector<Bytes> seeds;
  const std::uint8_t custom25 = l::kRequestPayloadBytes - 1;  // 1 + 24 % 64 = 25
  // Good request frame.
  Bytes s{custom25, 0};
  append(s, frame(1, l::kRequestPayloadBytes, 0x10));
  seeds.push_back(s);
  // Solved and refused responses, garbage between them.
  s = {5, 0};
  append(s, response_frame(2, 0x01, 0x33));
  append(s, {0x00, l::kSof, 0x17, l::kSof});
  append(s, response_frame(3, 0x04, 0x00));
  seeds.push_back(s);
  // Responses that must be rejected by unpack_response (valid CRC): reserved bit, reply 2,
  // status 3, refusal with torques.
  s = {9, 0};
  append(s, response_frame(4, 0x10, 0x20));
  append(s, response_frame(5, 0x08, 0x20));
  append(s, response_frame(6, 0x03, 0x20));
  append(s, response_frame(7, 0x04, 0x01));
  seeds.push_back(s);
  // Truncated request, then a good one; a frame with a flipped bit, then a good one.
  s = {custom25, 0};
  Bytes t = frame(8, l::kRequestPayloadBytes, 0x44);
  t.resize(11);
  append(s, t);
  append(s, frame(9, l::kRequestPayloadBytes, 0x45));
  Bytes c = frame(10, l::kRequestPayloadBytes, 0x46);
  c[7] ^= 0x04;
  append(s, c);
  append(s, frame(11, l::kRequestPayloadBytes, 0x47));
  seeds.push_back(s);
  // Small custom size (5) with flushes every 37 bytes.
  s = {4, 37};
  for (int k = 0; k < 6; ++k) append(s, frame(static_cast<std::uint8_t>(20 + k), 5, static_cast<std::uint8_t>(k)));
  seeds.push_back(s);
  // All three sizes back to back.
  s = {63, 0};
  append(s, frame(30, 64, 0x70));
  append(s, frame(31, l::kResponsePayloadBytes, 0x71));
  append(s, frame(32, l::kRequestPayloadBytes, 0x72));
  seeds.push_back(s);

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "tva_link_fuzz_seeds: cannot create " << out << ": " << ec.message() << "\n";
    return 1;
  }
  std::string list;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const std::filesystem::path p = std::filesystem::path(out) / ("seed_" + std::to_string(k) + ".bin");
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(seeds[k].data()), static_cast<std::streamsize>(seeds[k].size()));
    if (!f) {
      std::cerr << "tva_link_fuzz_seeds: cannot write " << p << "\n";
      return 1;
    }
    list += (k ? "," : "") + std::filesystem::absolute(p).string();
  }
  std::ofstream lf(std::filesystem::path(out) / "seeds.txt");
  lf << list;
  if (!lf) {
    std::cerr << "tva_link_fuzz_seeds: cannot write the list file\n";
    return 1;
  }
  std::cout << "tva_link_fuzz_seeds: " << seeds.size() << " seeds in " << out << "\n";
  return 0;
}
