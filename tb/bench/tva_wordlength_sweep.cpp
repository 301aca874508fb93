// tva_wordlength_sweep - the fixed-point PSO-MPC allocator (hls/alloc) instantiated at a
// compile-time list of word-length configurations FxConfigT<slip_frac, coef_width>, each run over
// the same request sequences and compared with the golden PSO (mpc_golden):
// gap = 100 (J_fx - J_golden) / J_golden, J_fx = the fixed-point plan's cost evaluated in double
// by the golden MpcModel (as csim_quality.cpp). Writes sweep.csv and sweep.md.
//
// Each instantiation compiles the whole design, so the list (kSweep) is kept short.
// One configuration runs alone with --slip-frac/--coef-width (one per process, as the campaign
// runner runs them); --json writes the rows of a run; --merge-csv writes the table of rows
// measured apart (tb/bench/merge_sweep_runs.py turns the runner's result files into such a CSV).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "alloc/allocator.hpp"
#include "alloc/config.hpp"
#include "alloc/csim_allocator.hpp"
#include "alloc/csim_quality.hpp"
#include "alloc/mpc_allocators.hpp"
#include "alloc/mpc_model.hpp"
#include "alloc/quality.hpp"
#include "alloc/request_io.hpp"
#include "apps/cli.hpp"
#include "apps/common_opts.hpp"
#include "json.hpp"
#include "report.hpp"
#include "scenario.hpp"

namespace tva {
namespace {

// Acceptance targets of the fixed-point allocator against the golden PSO, and the margin the
// chosen word lengths keep (hls/alloc/csim_quality.hpp).
constexpr double kTargetMedianPct = hls::kFxTargetMedianPct;
constexpr double kTargetP99Pct = hls::kFxTargetP99Pct;
constexpr double kMargin = hls::kWordLengthMargin;

// Default request set: the paper's two scenarios and its critical driving condition (the slip
// penalty acting on measured spinning slips, the secant branch of the stiffness) recorded in
// closed loop with mpc_golden, the first kDefaultPerScenario requests of each (4,500 in all).
constexpr const char* kDefaultScenarios[] = {"dlc_mu0.8_80kmh", "dlc_mu0.3_60kmh",
                                             kTractionScenario};
constexpr std::size_t kDefaultPerScenario = 1500;
// and kDefaultSlipLimited requests at the friction limit (slip_limited_requests).
constexpr std::size_t kDefaultSlipLimited = 1000;

// The sweep. The chosen configuration (FxConfig) is one of the points; slip fraction bits vary
// at coefficient width 18 (one Stratix III 18x18 operand) from where the p99 target is missed to
// well past the margin, one by one around the margin, and narrower coefficient widths are
// measured at two slip fractions (one line per coefficient width in the plot).
template <int S, int C>
using Cfg = hls::FxConfigT<S, C>;
using kSweep = std::tuple<Cfg<10, 18>, Cfg<12, 18>, Cfg<14, 18>, Cfg<16, 18>, Cfg<17, 18>,
                          Cfg<18, 18>, Cfg<19, 18>, Cfg<20, 18>, Cfg<22, 18>, Cfg<24, 18>,
                          Cfg<16, 14>, Cfg<20, 14>, Cfg<20, 10>>;

struct Row {
  int slip_frac = 0, coef_width = 0;
  bool chosen = false;
  std::size_t n = 0;
  double median = 0, p99 = 0, max = 0, min = 0, max_sum_err = 0;
  double seconds = 0;
  bool meets() const { return median <= kTargetMedianPct && p99 <= kTargetP99Pct; }
  bool meets_with_margin() const {
    return median <= kTargetMedianPct / kMargin && p99 <= kTargetP99Pct / kMargin;
  }
};

// (slip_frac, coef_width) of every configuration of the sweep, in kSweep order.
using Pair = std::pair<int, int>;
template <class... Cs>
std::vector<Pair> pairs_of(std::tuple<Cs...>*) {
  return {Pair{Cs::slip_frac_bits, Cs::coef_width}...};
}
const std::vector<Pair>& sweep_pairs() {
  static const std::vector<Pair> pairs = pairs_of(static_cast<kSweep*>(nullptr));
  return pairs;
}
std::string pair_list(const std::vector<Pair>& pairs) {
  std::string s;
  for (const Pair& p : pairs) {
    if (!s.empty()) s.append(", ");
    s.append(std::to_string(p.first) + "/" + std::to_string(p.second));
  }
  return s;
}
constexpr Pair kChosenPair{hls::FxConfig::slip_frac_bits, hls::FxConfig::coef_width};

// Golden PSO cost of every request, each sequence through a fresh mpc_golden in order.
std::vector<std::vector<double>> golden_costs(const std::vector<std::vector<AllocRequest>>& seqs,
                                              bool quiet) {
  const VehicleParams p{};
  std::size_t total = 0, done = 0;
  for (const auto& s : seqs) total += s.size();
  std::vector<std::vector<double>> out;
  for (const auto& s : seqs) {
    MpcGoldenAllocator gold(p);
    std::vector<double> c;
    c.reserve(s.size());
    for (const AllocRequest& r : s) {
      gold.allocate(r);
      c.push_back(gold.last().cost);
      ++done;
      if (!quiet && (done % 250 == 0 || done == total))
        cli::progress_line("golden", static_cast<int>(done), static_cast<int>(total));
    }
    out.push_back(std::move(c));
  }
  return out;
}

template <class C>
Row run_config(const std::vector<std::vector<AllocRequest>>& seqs,
               const std::vector<std::vector<double>>& gold, bool quiet) {
  const VehicleParams p{};
  Row row;
  row.slip_frac = C::slip_frac_bits;
  row.coef_width = C::coef_width;
  row.chosen = std::is_same_v<C, hls::FxConfig>;
  const std::string label = "slip " + std::to_string(row.slip_frac) + " coef " +
                            std::to_string(row.coef_width);
  std::size_t total = 0;
  for (const auto& s : seqs) total += s.size();
  std::vector<double> gaps;
  gaps.reserve(total);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t q = 0; q < seqs.size(); ++q) {
    hls::CsimAllocatorT<C> fx;  // fresh per sequence, requests in order (warm starts carried)
    for (std::size_t k = 0; k < seqs[q].size(); ++k) {
      const AllocRequest& r = seqs[q][k];
      const AllocResponse a = fx.allocate(r);
      const MpcModel m(r, p);
      Plan u;
      const auto& fp = fx.core().last_plan();
      for (int j = 0; j < kHorizon; ++j)
        for (int i = 0; i < kWheels; ++i) u[j][i] = fp.t[j][i].to_double();
      const double jf = m.cost(u), jg = gold[q][k];
      gaps.push_back(100.0 * (jf - jg) / std::max(jg, kQualityMinDenominator));
      double sum = 0.0;
      for (double t : a.tc) sum += t;
      row.max_sum_err = std::max(row.max_sum_err, std::abs(sum - m.tt()));
      if (!quiet && (gaps.size() % 250 == 0 || gaps.size() == total))
        cli::progress_line(label, static_cast<int>(gaps.size()), static_cast<int>(total));
    }
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.n = gaps.size();
  if (!gaps.empty()) {
    row.median = median(gaps);
    row.p99 = percentile_nearest_rank(gaps, 99.0);
    row.max = *std::max_element(gaps.begin(), gaps.end());
    row.min = *std::min_element(gaps.begin(), gaps.end());
  }
  return row;
}

// Every configuration of the sweep, or only `only` (one of them).
template <class... Cs>
std::vector<Row> run_all(std::tuple<Cs...>*, const std::vector<std::vector<AllocRequest>>& seqs,
                         const std::vector<std::vector<double>>& gold, bool quiet,
                         const std::optional<Pair>& only) {
  std::vector<Row> rows;
  const auto one = [&]<class C>() {
    if (!only || *only == Pair{C::slip_frac_bits, C::coef_width})
      rows.push_back(run_config<C>(seqs, gold, quiet));
  };
  (one.template operator()<Cs>(), ...);
  return rows;
}

// Requests at the friction limit, so that the slip penalty of eq. (18) acts (the closed-loop
// runs stay below it nearly everywhere): realistic requests on low friction with every slip
// drawn around its limit min(kappa_max, mu Fz / Kx) (0.8 .. 1.25 of it, either sign) and a large
// total torque. Validated like any request.
std::vector<AllocRequest> slip_limited_requests(std::size_t n, std::uint64_t seed) {
  const VehicleParams p{};
  const TyreParams tyre{};
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<AllocRequest> out = realistic_requests(n, seed, p);
  for (AllocRequest& r : out) {
    r.mu = 0.15 + 0.35 * U(g);
    r.tt = (U(g) < 0.8 ? 1.0 : -1.0) * (400.0 + 1400.0 * U(g));
    for (int i = 0; i < kWheels; ++i) {
      const double lim = slip_limit(r.fz[i], r.mu, p, tyre);
      r.kappa[i] = (U(g) < 0.85 ? 1.0 : -1.0) * lim * (0.8 + 0.45 * U(g));
    }
    validate(r, p);
  }
  return out;
}

std::vector<std::vector<AllocRequest>> default_requests(bool quiet) {
  std::vector<std::vector<AllocRequest>> seqs;
  seqs.push_back(slip_limited_requests(kDefaultSlipLimited, 2015));
  for (const char* sc : kDefaultScenarios) {
    if (!quiet) std::fprintf(stderr, "[record] %s with mpc_golden\n", sc);
    std::vector<AllocRequest> r =
        run_one(scenario_by_name(sc), "mpc_golden", PsoConfig{}, ControlParams{}, true).requests;
    if (r.size() > kDefaultPerScenario) r.resize(kDefaultPerScenario);
    seqs.push_back(std::move(r));
  }
  return seqs;
}

void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::ofstream os(path);
  if (!os) throw std::runtime_error("cannot write " + path);
  os << "slip_frac_bits,coef_width,chosen,requests,gap_median_pct,gap_p99_pct,gap_max_pct,"
        "gap_min_pct,max_sum_error_nm,meets_targets,meets_with_margin,seconds,target_median_pct,"
        "target_p99_pct,margin\n";
  char buf[512];
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,%.1f,%g,%g,%g\n",
                  r.slip_frac, r.coef_width, r.chosen ? 1 : 0, r.n, r.median, r.p99, r.max, r.min,
                  r.max_sum_err, r.meets() ? 1 : 0, r.meets_with_margin() ? 1 : 0, r.seconds,
                  kTargetMedianPct, kTargetP99Pct, kMargin);
    os << buf;
  }
  if (!os) throw std::runtime_error("error writing " + path);
}

// `missing`: the configurations of the sweep without a row (a run of one configuration, a merge
// of runs that lacks some); the sentences below the table are about the measured rows only.
void write_md(const std::string& path, const std::vector<Row>& rows, const std::string& source,
              std::size_t n_requests, const std::vector<Pair>& missing) {
  std::ofstream os(path);
  if (!os) throw std::runtime_error("cannot write " + path);
  char buf[512];
  os << "# Word-length sweep of the fixed-point allocator\n\n";
  os << "Requests: " << n_requests << " (" << source << "). Gap = 100 (J_fx - J_golden) / "
     << "J_golden, J_fx evaluated in double by the golden MpcModel. Targets: median <= "
     << kTargetMedianPct << " %, p99 <= " << kTargetP99Pct << " %.\n\n";
  os << "| slip frac bits | coef width | median % | p99 % | max % | max \\|sum Tc - Tt\\| Nm | "
        "targets |\n|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %d%s | %d | %.4f | %.4f | %.3f | %.2e | %s |\n",
                  r.slip_frac, r.chosen ? " (chosen)" : "", r.coef_width, r.median, r.p99, r.max,
                  r.max_sum_err,
                  r.meets_with_margin() ? "met, margin" : (r.meets() ? "met" : "MISSED"));
    os << buf;
  }
  os << "\n";
  if (!missing.empty())
    os << "Not measured (slip_frac/coef_width): " << pair_list(missing)
       << "; the sentences below are about the measured configurations only.\n\n";
  // "Smallest" on Stratix III: fewest bits of the slip state first (the evaluator's widest
  // datapath: its 24 state products, 12 Mz products and 12 dead-zone squares grow with it);
  // then fewest 18-bit multiplier operands per coefficient (a coefficient of up to 18 bits costs
  // the same 18x18 block as a narrower one); then the lower p99.
  auto smaller = [](const Row& a, const Row& b) {
    const int sa = 5 + a.slip_frac, sb = 5 + b.slip_frac;
    if (sa != sb) return sa < sb;
    const int ma = (a.coef_width + 17) / 18, mb = (b.coef_width + 17) / 18;
    if (ma != mb) return ma < mb;
    return a.p99 < b.p99;
  };
  auto smallest = [&](bool with_margin) {
    const Row* best = nullptr;
    for (const Row& r : rows) {
      if (!(with_margin ? r.meets_with_margin() : r.meets())) continue;
      if (!best || smaller(r, *best)) best = &r;
    }
    return best;
  };
  for (const bool with_margin : {false, true}) {
    const Row* best = smallest(with_margin);
    const std::string what =
        with_margin ? "the targets with margin x" + std::to_string(static_cast<int>(kMargin)) +
                          " (median <= " + std::to_string(kTargetMedianPct / kMargin).substr(0, 4) +
                          " %, p99 <= " + std::to_string(kTargetP99Pct / kMargin).substr(0, 4) + " %)"
                    : std::string("the targets");
    if (best) {
      std::snprintf(buf, sizeof buf,
                    "Smallest configuration meeting %s (fewest slip-state bits, then 18-bit operands per coefficient, then lowest p99): "
                    "slip_frac %d, coef_width %d (%d + %d bits), median %.4f %%, p99 %.4f %%.\n\n",
                    what.c_str(), best->slip_frac, best->coef_width, 5 + best->slip_frac,
                    best->coef_width, best->median, best->p99);
      os << buf;
    } else {
      os << "No configuration of the sweep meets " << what << ".\n\n";
    }
  }
  const Row* pick = smallest(true);
  for (const Row& r : rows) {
    if (!r.chosen) continue;
    std::snprintf(buf, sizeof buf,
                  "Chosen configuration (FxConfig): slip_frac %d, coef_width %d: median %.4f %% "
                  "against %.0f %% (x%.0f below), p99 %.4f %% against %.0f %% (x%.1f below); %s; "
                  "%s.\n",
                  r.slip_frac, r.coef_width, r.median, kTargetMedianPct,
                  kTargetMedianPct / std::max(std::abs(r.median), 1e-9), r.p99, kTargetP99Pct,
                  kTargetP99Pct / std::max(std::abs(r.p99), 1e-9),
                  r.meets_with_margin() ? "meets the targets with the margin"
                                        : (r.meets() ? "meets the targets WITHOUT the margin"
                                                     : "MISSES the targets"),
                  pick == &r ? "it is the smallest such configuration of the sweep"
                             : "it is NOT the smallest configuration meeting them with the margin");
    os << buf;
  }
  if (!os) throw std::runtime_error("error writing " + path);
}

// The rows of a run as JSON: {"rows": [...], "source", "requests", "wall_s"}; the row keys are
// the columns of sweep.csv (numbers round-trip through the Json writer), its seconds column
// named "wall_s" as every machine-dependent time (the campaign runner keeps those out of its
// result files).
Json rows_json(const std::vector<Row>& rows, const std::string& source, std::size_t n_requests,
               double wall_s) {
  Json arr = Json::array();
  for (const Row& r : rows) {
    Json o = Json::object();
    o["slip_frac_bits"] = r.slip_frac;
    o["coef_width"] = r.coef_width;
    o["chosen"] = r.chosen;
    o["requests"] = r.n;
    o["gap_median_pct"] = r.median;
    o["gap_p99_pct"] = r.p99;
    o["gap_max_pct"] = r.max;
    o["gap_min_pct"] = r.min;
    o["max_sum_error_nm"] = r.max_sum_err;
    o["meets_targets"] = r.meets();
    o["meets_with_margin"] = r.meets_with_margin();
    o["wall_s"] = r.seconds;
    o["target_median_pct"] = kTargetMedianPct;
    o["target_p99_pct"] = kTargetP99Pct;
    o["margin"] = kMargin;
    arr.push_back(std::move(o));
  }
  Json j = Json::object();
  j["rows"] = std::move(arr);
  j["source"] = source;
  j["requests"] = n_requests;
  j["wall_s"] = wall_s;
  return j;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  std::istringstream is(line);
  while (std::getline(is, cur, ',')) f.push_back(cur);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

// Rows of a CSV with sweep.csv's columns (any order; meets_targets and meets_with_margin are
// optional and, when present, must agree with the row's gaps). The numbers are read as written:
// a CSV of full-precision numbers (merge_sweep_runs.py) gives back the runs' doubles. Every row
// must be a configuration of the sweep, once, measured against this build's targets.
std::vector<Row> read_rows_csv(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw std::runtime_error("cannot read " + path);
  std::string line;
  if (!std::getline(is, line)) throw std::runtime_error(path + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::map<std::string, std::size_t> col;
  {
    const std::vector<std::string> h = split_csv_line(line);
    for (std::size_t i = 0; i < h.size(); ++i) col[h[i]] = i;
  }
  for (const char* name : {"slip_frac_bits", "coef_width", "chosen", "requests", "gap_median_pct",
                           "gap_p99_pct", "gap_max_pct", "gap_min_pct", "max_sum_error_nm",
                           "seconds", "target_median_pct", "target_p99_pct", "margin"})
    if (!col.count(name)) throw std::runtime_error(path + ": no column '" + name + "'");
  std::vector<Row> rows;
  for (int ln = 2; std::getline(is, line); ++ln) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(ln) + ": ";
    if (f.size() != col.size())
      throw std::runtime_error(where + std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(col.size()));
    const auto num = [&](const char* name) {
      const std::string& s = f[col.at(name)];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || !std::isfinite(v))
        throw std::runtime_error(where + name + ": '" + s + "' is not a finite number");
      return v;
    };
    const auto integer = [&](const char* name, double lo, double hi) {
      const double v = num(name);
      if (v != std::floor(v) || v < lo || v > hi)
        throw std::runtime_error(where + name + ": '" + f[col.at(name)] +
                                 "' is not an integer in [" +
                                 std::to_string(static_cast<long long>(lo)) + ", " +
                                 std::to_string(static_cast<long long>(hi)) + "]");
      return static_cast<long long>(v);
    };
    Row r;
    r.slip_frac = static_cast<int>(integer("slip_frac_bits", 0, 64));
    r.coef_width = static_cast<int>(integer("coef_width", 0, 64));
    r.chosen = integer("chosen", 0, 1) == 1;
    r.n = static_cast<std::size_t>(integer("requests", 1, 1e15));
    r.median = num("gap_median_pct");
    r.p99 = num("gap_p99_pct");
    r.max = num("gap_max_pct");
    r.min = num("gap_min_pct");
    r.max_sum_err = num("max_sum_error_nm");
    // The time a configuration took may be unknown (empty): it is not a measured quantity of
    // the table, only its cost.
    r.seconds = f[col.at("seconds")].empty() ? std::nan("") : num("seconds");
    const Pair pr{r.slip_frac, r.coef_width};
    const std::string cfg =
        "slip_frac " + std::to_string(pr.first) + " coef_width " + std::to_string(pr.second);
    if (std::find(sweep_pairs().begin(), sweep_pairs().end(), pr) == sweep_pairs().end())
      throw std::runtime_error(where + cfg + " is not a configuration of the sweep (" +
                               pair_list(sweep_pairs()) + ")");
    if (r.chosen != (pr == kChosenPair))
      throw std::runtime_error(where + cfg + ": chosen " + (r.chosen ? "1" : "0") +
                               ", but FxConfig is slip_frac " + std::to_string(kChosenPair.first) +
                               " coef_width " + std::to_string(kChosenPair.second));
    const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
    if (!same(num("target_median_pct"), kTargetMedianPct) ||
        !same(num("target_p99_pct"), kTargetP99Pct) || !same(num("margin"), kMargin))
      throw std::runtime_error(where + cfg + ": measured against other targets than this "
                               "program's (median " + f[col.at("target_median_pct")] +
                               ", p99 " + f[col.at("target_p99_pct")] + ", margin " +
                               f[col.at("margin")] + ")");
    if (col.count("meets_targets") && (integer("meets_targets", 0, 1) == 1) != r.meets())
      throw std::runtime_error(where + cfg + ": meets_targets disagrees with the gaps");
    if (col.count("meets_with_margin") &&
        (integer("meets_with_margin", 0, 1) == 1) != r.meets_with_margin())
      throw std::runtime_error(where + cfg + ": meets_with_margin disagrees with the gaps");
    for (const Row& o : rows)
      if (Pair{o.slip_frac, o.coef_width} == pr)
        throw std::runtime_error(where + cfg + " appears twice");
    if (!rows.empty() && rows.front().n != r.n)
      throw std::runtime_error(where + cfg + ": " + std::to_string(r.n) + " requests, " +
                               std::to_string(rows.front().n) + " in the first row (one request "
                               "set per table)");
    rows.push_back(r);
  }
  if (rows.empty()) throw std::runtime_error(path + ": no rows");
  return rows;
}

// The configurations of the sweep without a row in `rows`, in kSweep order.
std::vector<Pair> missing_of(const std::vector<Row>& rows) {
  std::vector<Pair> missing;
  for (const Pair& p : sweep_pairs())
    if (std::none_of(rows.begin(), rows.end(),
                     [&](const Row& r) { return Pair{r.slip_frac, r.coef_width} == p; }))
      missing.push_back(p);
  return missing;
}

// sweep.csv and sweep.md of rows measured apart, in kSweep order; the configurations without a
// row are named on stderr and in sweep.md.
int merge(const std::string& csv, const std::string& source, const std::string& out, bool quiet) {
  const std::vector<Row> in = read_rows_csv(csv);
  std::vector<Row> rows;
  for (const Pair& p : sweep_pairs()) {
    const auto it = std::find_if(in.begin(), in.end(), [&](const Row& r) {
      return Pair{r.slip_frac, r.coef_width} == p;
    });
    if (it != in.end()) rows.push_back(*it);
  }
  const std::vector<Pair> missing = missing_of(rows);
  if (!missing.empty())
    std::fprintf(stderr, "tva_wordlength_sweep: %zu of %zu configurations missing "
                 "(slip_frac/coef_width): %s\n", missing.size(), sweep_pairs().size(),
                 pair_list(missing).c_str());
  std::filesystem::create_directories(out);
  write_csv(out + "/sweep.csv", rows);
  write_md(out + "/sweep.md", rows, source, rows.front().n, missing);
  if (!quiet)
    std::fprintf(stderr, "merged %zu rows into %s/sweep.csv and %s/sweep.md\n", rows.size(),
                 out.c_str(), out.c_str());
  return 0;
}

void write_json(const std::string& path, const Json& j) {
  std::ofstream os(path);
  if (!os) throw std::runtime_error("cannot write " + path);
  j.write(os);
  os << "\n";
  if (!os) throw std::runtime_error("error writing " + path);
}

int run(int argc, char** argv) {
  cli::Parser ps("tva_wordlength_sweep",
                 "Runs the fixed-point allocator at a compile-time list of word lengths "
                 "(FxConfigT<slip_frac, coef_width>) over request sequences and compares each "
                 "with the golden PSO; writes sweep.csv and sweep.md. --slip-frac/--coef-width "
                 "run one configuration (one per process); the table of such runs: "
                 "/usr/bin/python3 tb/bench/merge_sweep_runs.py --out DIR RUN.json... (runner "
                 "result files or --json outputs, or folders of them), which checks them and "
                 "writes it through --merge-csv.");
  ps.option("requests", "FILE.csv",
            "request CSV (golden/alloc/request_io.hpp format), replayed as one sequence; default: "
            "1000 requests at the friction limit and dlc_mu0.8_80kmh, dlc_mu0.3_60kmh and "
            "dlc_mu0.3_60kmh_traction recorded with mpc_golden, 1500 requests each");
  ps.option("out", "DIR", "output folder of sweep.csv and sweep.md (created if missing; default: "
            "the current folder, or with --json and without --merge-csv none: only the JSON)");
  ps.option("slip-frac", "N", "run only the configuration slip_frac N, coef_width M of the sweep "
            "(with --coef-width; pairs: " + pair_list(sweep_pairs()) + ")");
  ps.option("coef-width", "M", "see --slip-frac");
  ps.option("json", "FILE", "also write the run's rows as JSON: {\"rows\": [{the columns of "
            "sweep.csv}], \"source\", \"requests\", \"wall_s\"}");
  ps.option("merge-csv", "ROWS.csv", "run nothing: write sweep.csv and sweep.md of the rows of "
            "ROWS.csv (sweep.csv's columns, configurations of the sweep in any order, each once; "
            "missing ones are named on stderr), in the sweep's order. "
            "tb/bench/merge_sweep_runs.py makes ROWS.csv of the campaign runner's result files");
  ps.option("source", "TEXT", "with --merge-csv: the description of the requests in sweep.md "
            "(the runs' \"source\")");
  ps.flag("list", "run nothing: print the configurations of the sweep, one \"slip_frac "
          "coef_width\" pair per line, in the sweep's order");
  ps.flag("quiet", "no progress lines on stderr");
  ps.flag("help", "this text");
  ps.parse(argc, argv);
  if (ps.has("help")) {
    std::printf("%s", ps.help().c_str());
    return 0;
  }
  if (ps.has("list")) {
    for (const Pair& p : sweep_pairs()) std::printf("%d %d\n", p.first, p.second);
    return 0;
  }
  const bool quiet = ps.has("quiet");

  if (auto csv = ps.str("merge-csv")) {
    for (const char* o : {"requests", "slip-frac", "coef-width", "json"})
      if (ps.has(o))
        throw cli::UsageError(std::string("--merge-csv runs nothing; --") + o + " does not apply");
    const auto source = ps.str("source");
    if (!source) throw cli::UsageError("--merge-csv needs --source TEXT");
    return merge(*csv, *source, ps.str("out").value_or("."), quiet);
  }
  if (ps.has("source")) throw cli::UsageError("--source applies to --merge-csv only");
  std::optional<Pair> only;
  if (ps.has("slip-frac") != ps.has("coef-width"))
    throw cli::UsageError("--slip-frac and --coef-width go together");
  if (ps.has("slip-frac")) {
    only = Pair{static_cast<int>(*ps.integer("slip-frac", 0, 64)),
                static_cast<int>(*ps.integer("coef-width", 0, 64))};
    if (std::find(sweep_pairs().begin(), sweep_pairs().end(), *only) == sweep_pairs().end())
      throw cli::UsageError("slip_frac " + std::to_string(only->first) + " coef_width " +
                            std::to_string(only->second) +
                            " is not a configuration of the sweep; the configurations "
                            "(slip_frac/coef_width): " + pair_list(sweep_pairs()));
  }
  // Without --out, a run with --json writes only the JSON (a campaign's runs leave no table
  // behind in their working folder).
  const std::optional<std::string> out =
      ps.has("out") || !ps.has("json") ? std::optional<std::string>(ps.str("out").value_or("."))
                                       : std::nullopt;
  const auto t_start = std::chrono::steady_clock::now();

  std::vector<std::vector<AllocRequest>> seqs;
  std::string source;
  if (auto f = ps.str("requests")) {
    seqs.push_back(load_requests(*f));
    if (seqs.back().empty()) throw std::runtime_error(*f + ": no requests");
    const VehicleParams p{};
    for (std::size_t k = 0; k < seqs.back().size(); ++k) {
      try {
        validate(seqs.back()[k], p);
      } catch (const std::exception& e) {
        throw std::runtime_error(*f + ": request " + std::to_string(k + 1) + ": " + e.what());
      }
    }
    source = *f;
  } else {
    seqs = default_requests(quiet);
    std::string names;
    for (const char* sc : kDefaultScenarios) {
      if (!names.empty()) names.append(", ");
      names.append(sc);
    }
    source = std::to_string(kDefaultSlipLimited) +
             " requests at the friction limit (slip penalty active) and the closed-loop requests "
             "of " + names + " recorded with mpc_golden, first " +
             std::to_string(kDefaultPerScenario) + " of each";
  }
  std::size_t n = 0;
  for (const auto& s : seqs) n += s.size();

  if (out) std::filesystem::create_directories(*out);
  const auto gold = golden_costs(seqs, quiet);
  const std::vector<Row> rows = run_all(static_cast<kSweep*>(nullptr), seqs, gold, quiet, only);
  if (out) {
    write_csv(*out + "/sweep.csv", rows);
    write_md(*out + "/sweep.md", rows, source, n, missing_of(rows));
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (auto f = ps.str("json")) write_json(*f, rows_json(rows, source, n, wall_s));
  if (!quiet) {
    std::string what;
    if (out) what = *out + "/sweep.csv and " + *out + "/sweep.md";
    if (auto f = ps.str("json")) what += (what.empty() ? "" : " and ") + *f;
    std::fprintf(stderr, "wrote %s (%.1f s)\n", what.c_str(), wall_s);
  }
  return 0;
}

}  // namespace
}  // namespace tva

int main(int argc, char** argv) { return tva::cli::run_main("tva_wordlength_sweep", argc, argv, tva::run); }
