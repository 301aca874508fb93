// tva_alloc_quality: PSO vs exact optimum over a set of requests (the report's allocator_quality).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include "alloc/mpc_config.hpp"
#include "alloc/quality.hpp"
#include "alloc/request_io.hpp"

namespace {

constexpr const char* kUsage =
    "Usage: tva_alloc_quality [options]\n"
    "Solves every request with the PSO (mpc_golden, warm-started in order as in the closed loop)\n"
    "and with the exact solver, and prints the median / p99 of the relative cost gap.\n"
    "\n"
    "Options:\n"
    "  --requests FILE.csv   requests to evaluate (request_io CSV); default: N generated\n"
    "                        realistic requests (golden/alloc/quality.hpp)\n"
    "  --count N             number of generated requests (default 1000)\n"
    "  --seed S              seed of the generated requests (default 1)\n"
    "  --particles P         PSO particles (default: PsoConfig in mpc_config.hpp)\n"
    "  --iterations I        PSO iterations (default: PsoConfig)\n"
    "  --inertia W           PSO inertia w (default: PsoConfig)\n"
    "  --c1 C, --c2 C        PSO acceleration coefficients (default: PsoConfig)\n"
    "  --vmax-frac F         velocity clamp as a fraction of the range (default: PsoConfig)\n"
    "  --pattern N           pattern-search iterations after the swarm's (default: PsoConfig)\n"
    "  --pattern-step S      first pattern-search step [Nm] (default: PsoConfig)\n"
    "  --pattern-level K     pattern-search iterations per step size (default: PsoConfig)\n"
    "  --gbest-delay G       evaluations before a result is the gbest a move sees; 0 =\n"
    "                        synchronous, end of the previous iteration (default: PsoConfig)\n"
    "  --pso-seed S          PSO random seed (default: PsoConfig)\n"
    "  --json OUT            write the result as a JSON object to OUT\n"
    "  --csv-out OUT         write per-instance costs (j_pso, j_exact, j_floor, gaps) to OUT\n"
    "  --quiet               no progress lines on stderr\n"
    "  -h, --help            this text\n";

[[noreturn]] void fail(const std::string& msg) {
  std::fprintf(stderr, "tva_alloc_quality: %s\n(try --help)\n", msg.c_str());
  std::exit(2);
}

long parse_int(const std::string& opt, const std::string& s, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 0);
  if (s.empty() || *end != '\0' || v < lo || v > hi) {
    fail(opt + ": '" + s + "' is not an integer in [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  }
  return v;
}

unsigned long long parse_u64(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 0);
  if (s.empty() || *end != '\0' || s[0] == '-') fail(opt + ": '" + s + "' is not an unsigned integer");
  return v;
}

double parse_double(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) fail(opt + ": '" + s + "' is not a finite number");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string requests_path, json_path, csv_out;
  long count = 1000;
  unsigned long long seed = 1;
  bool quiet = false;
  tva::PsoConfig pc{};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) fail(a + " needs a value");
      return argv[++k];
    };
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--requests") {
      requests_path = value();
    } else if (a == "--count") {
      count = parse_int(a, value(), 1, 10000000);
    } else if (a == "--seed") {
      seed = parse_u64(a, value());
    } else if (a == "--particles") {
      pc.particles = static_cast<int>(parse_int(a, value(), 1, 1 << 20));
    } else if (a == "--iterations") {
      pc.iterations = static_cast<int>(parse_int(a, value(), 0, 1 << 20));
    } else if (a == "--inertia") {
      pc.inertia = parse_double(a, value());
    } else if (a == "--c1") {
      pc.c1 = parse_double(a, value());
    } else if (a == "--c2") {
      pc.c2 = parse_double(a, value());
    } else if (a == "--vmax-frac") {
      pc.vmax_frac = parse_double(a, value());
      if (!(pc.vmax_frac > 0.0)) fail("--vmax-frac must be > 0");
    } else if (a == "--pattern") {
      pc.pattern_iterations = static_cast<int>(parse_int(a, value(), 0, 1 << 20));
    } else if (a == "--pattern-step") {
      pc.pattern_step = parse_double(a, value());
      if (!(pc.pattern_step > 0.0)) fail("--pattern-step must be > 0");
    } else if (a == "--pattern-level") {
      pc.pattern_level_iterations = static_cast<int>(parse_int(a, value(), 1, 1 << 20));
    } else if (a == "--gbest-delay") {
      pc.gbest_delay = static_cast<int>(parse_int(a, value(), 0, 1 << 20));
    } else if (a == "--pso-seed") {
      pc.seed = parse_u64(a, value());
    } else if (a == "--json") {
      json_path = value();
    } else if (a == "--csv-out") {
      csv_out = value();
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      fail("unknown argument '" + a + "'");
    }
  }

  try {
    const tva::VehicleParams vp{};
    const std::vector<tva::AllocRequest> reqs =
        requests_path.empty() ? tva::realistic_requests(static_cast<std::size_t>(count), seed, vp)
                              : tva::load_requests(requests_path);
    if (reqs.empty()) fail("no requests in " + requests_path);
    const std::size_t step = reqs.size() >= 20 ? reqs.size() / 20 : 1;
    const auto progress = [&](std::size_t done, std::size_t total) {
      if (!quiet && (done % step == 0 || done == total)) {
        std::fprintf(stderr, "tva_alloc_quality: %zu / %zu requests\n", done, total);
      }
    };
    const tva::QualityReport q =
        tva::evaluate_quality(reqs, vp, tva::MpcConfig{}, pc, tva::ExactConfig{}, progress);
    std::printf("instances %zu, particles %d, iterations %d + %d pattern, evaluations per solve %d\n",
                q.instances, q.particles, q.iterations, q.pattern_iterations, q.evaluations_per_solve);
    std::printf("gap               median %.4f %%  p99 %.4f %%  max %.4f %%\n", q.gap_median_pct,
                q.gap_p99_pct, q.gap_max_pct);
    std::printf("gap controllable  median %.4f %%  p99 %.4f %%  max %.4f %%\n",
                q.gap_ctrl_median_pct, q.gap_ctrl_p99_pct, q.gap_ctrl_max_pct);
    if (!json_path.empty()) {
      std::ofstream os(json_path);
      if (!os) fail("cannot write " + json_path);
      os << tva::quality_json(q) << '\n';
      if (!os) fail("write error on " + json_path);
    }
    if (!csv_out.empty()) {
      std::ofstream os(csv_out);
      if (!os) fail("cannot write " + csv_out);
      os << "j_pso,j_exact,j_floor,gap_pct,gap_ctrl_pct\n";
      char buf[200];
      for (const auto& in : q.per_instance) {
        std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.9g,%.9g\n", in.j_pso, in.j_exact,
                      in.j_floor, in.gap_pct, in.gap_ctrl_pct);
        os << buf;
      }
      if (!os) fail("write error on " + csv_out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tva_alloc_quality: %s\n", e.what());
    return 1;
  }
  return 0;
}
