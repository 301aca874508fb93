// tva_link_faults - the fault campaign on the Verilated board top (tb/rtl/link_faults.hpp):
// random bytes and corrupted request frames through the virtual RS232 line, bit by bit.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "apps/cli.hpp"
#include "json.hpp"
#include "link/protocol.hpp"
#include "rtl/link_faults.hpp"

namespace {

int run(int argc, char** argv) {
  tva::cli::Parser p("tva_link_faults",
                     "Random bytes and corrupted request frames into the Verilated board top over the\n"
                     "virtual RS232 line: no hang, no reply to a corrupted request, every good request\n"
                     "answered (solved or refused), solved torques equal to the C simulation's.\n"
                     "Exit status 1 when any check fails.");
  p.option("random-bytes", "N", "random bytes of phase A (default 1000000)");
  p.option("frames", "N", "corrupted frames of phase B (default 100000)");
  p.option("good-per-corrupted", "R", "good requests mixed into phase B per corrupted frame (default 0.25)");
  p.option("baud", "B", "115200, 921600, 3000000 or 6250000 (default 6250000: fastest to simulate)");
  p.option("seed", "S", "random seed (default 1)");
  p.option("json", "OUT", "write the result as JSON");
  p.flag("quiet", "no progress on stderr");
  p.flag("help", "this text");
  p.parse(argc, argv);
  if (p.has("help")) {
    std::cout << p.help();
    return 0;
  }
  tva::rtl::FaultCampaignConfig cfg;
  cfg.random_bytes = static_cast<std::uint64_t>(p.integer("random-bytes", 0, 1'000'000'000).value_or(1'000'000));
  cfg.corrupted_frames = static_cast<std::uint64_t>(p.integer("frames", 0, 100'000'000).value_or(100'000));
  cfg.good_per_corrupted = p.num("good-per-corrupted", 1e-3, 1e3).value_or(0.25);
  cfg.baud = p.integer("baud", 1, 100'000'000).value_or(tva::hls::link::kBaudMax);
  cfg.seed = static_cast<std::uint64_t>(p.integer("seed", 0, 1ll << 62).value_or(1));
  std::uint64_t last = ~0ull;
  if (!p.has("quiet")) {
    cfg.progress = [&](const std::string& phase, std::uint64_t k, std::uint64_t n) {
      const std::uint64_t pct = n ? 100 * k / n : 100;
      if (pct != last) std::fprintf(stderr, "\r%s: %3llu %%", phase.c_str(), static_cast<unsigned long long>(pct));
      if (k == n) std::fprintf(stderr, "\n");
      last = k == n ? ~0ull : pct;
    };
  }
  const tva::rtl::FaultCampaignResult r = tva::rtl::run_fault_campaign(cfg);
  tva::Json j = tva::Json::object();
  j["baud"] = static_cast<double>(cfg.baud);
  j["random_bytes"] = static_cast<double>(r.random_bytes);
  j["corrupted_frames"] = static_cast<double>(r.corrupted_frames);
  j["good_requests"] = static_cast<double>(r.good_requests);
  j["solved"] = static_cast<double>(r.solved);
  j["refused"] = static_cast<double>(r.refused);
  j["unanswered"] = static_cast<double>(r.unanswered);
  j["unexpected_replies"] = static_cast<double>(r.unexpected_replies);
  j["torque_mismatches"] = static_cast<double>(r.torque_mismatches);
  j["max_abs_torque_nm"] = r.max_abs_torque;
  j["clocks"] = static_cast<double>(r.clocks);
  j["wall_s"] = r.wall_s;
  j["sim_clocks_per_s"] = static_cast<double>(r.clocks) / r.wall_s;
  j["passed"] = r.passed();
  if (auto f = p.str("json")) {
    std::ofstream out(*f);
    if (!out) throw std::runtime_error("cannot write '" + *f + "'");
    j.write(out);
    out << "\n";
  }
  j.write(std::cout);
  std::cout << "\n";
  return r.passed() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return tva::cli::run_main("tva_link_faults", argc, argv, run); }
