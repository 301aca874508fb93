// rtl_sim.hpp - a clocked harness for a Verilated model in the GoogleTest benches (Verilator's
// modern main, examples/make_tracing_c): the VerilatedContext is owned by a unique_ptr, FST
// tracing is opened only on request, final() runs at the end. Tracing exists only in models
// compiled with it (VM_TRACE = 1: the tops, or every unit with -DTVA_RTL_TRACE_ALL=ON, see
// rtl/CMakeLists.txt); asking a model without it for a trace is an error.
//
//   tva::rtl::Sim<Vtva_foo> sim("foo");   // TVA_FST=dir -> writes dir/foo.fst
//   sim->in_i = 3;                         // drive inputs (sim-> is the model)
//   sim.tick();                            // one rising edge: the inputs above are sampled
//   EXPECT_EQ(sim->out_o, ...);            // outputs after that edge
//
// Clock convention of every bench: the model's clock is `clk_i`, reset `rst_ni` (active low,
// asynchronous assert, see rtl/README.md). tick() evaluates the falling half (clk = 0, inputs
// settle), then the rising edge; cycle() counts rising edges since construction. A test that
// says "latency N" means: inputs driven before tick k are visible at the outputs after tick
// k + N - 1.
#ifndef TVA_TESTS_RTL_SIM_HPP
#define TVA_TESTS_RTL_SIM_HPP

#include <verilated.h>
#if VM_TRACE
#include <verilated_fst_c.h>
#endif

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace tva::rtl {

template <class Model>
class Sim {
 public:
  // `name` names the trace file; tracing is on when `fst_path` is given (that file) or else when
  // the environment variable TVA_FST names a folder (created if missing; file <name>.fst there).
  explicit Sim(const std::string& name, const std::string& fst_path = {})
      : ctx_(std::make_unique<VerilatedContext>()) {
    ctx_->debug(0);
    ctx_->randReset(0);
    std::filesystem::path file;
    if (!fst_path.empty()) {
      file = fst_path;
    } else if (const char* dir = std::getenv("TVA_FST"); dir && *dir) {
      file = std::filesystem::path(dir) / (name + ".fst");
    }
#if VM_TRACE
    if (!file.empty()) ctx_->traceEverOn(true);
#endif
    top_ = std::make_unique<Model>(ctx_.get(), "TOP");
    if (!file.empty()) {
#if VM_TRACE
      if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
      trace_ = std::make_unique<VerilatedFstC>();
      top_->trace(trace_.get(), 99);
      trace_->open(file.c_str());
#else
      const std::string what = "Sim(" + name + "): trace " + file.string() +
                               " requested, but this model was compiled without tracing "
                               "(configure with -DTVA_RTL_TRACE_ALL=ON)";
      if (!fst_path.empty()) throw std::runtime_error(what);
      std::fprintf(stderr, "warning: %s; TVA_FST ignored\n", what.c_str());
#endif
    }
    top_->clk_i = 0;
    top_->rst_ni = 1;
    top_->eval();
  }
  ~Sim() {
    top_->final();
#if VM_TRACE
    if (trace_) trace_->close();
#endif
  }
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;

  Model* operator->() { return top_.get(); }
  Model& model() { return *top_; }

  // One rising clock edge.
  void tick() {
    top_->clk_i = 0;
    top_->eval();
    dump();
    top_->clk_i = 1;
    top_->eval();
    ++cycle_;
    dump();
  }
  void ticks(int n) {
    for (int k = 0; k < n; ++k) tick();
  }
  // Asserts reset for `n` edges, then releases it.
  void reset(int n = 2) {
    top_->rst_ni = 0;
    top_->eval();
    ticks(n);
    top_->rst_ni = 1;
    top_->eval();
  }
  std::uint64_t cycle() const { return cycle_; }

 private:
  void dump() {
#if VM_TRACE
    if (trace_) trace_->dump(static_cast<std::uint64_t>(2 * cycle_ + (top_->clk_i ? 1 : 0)));
#endif
  }
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Model> top_;
#if VM_TRACE
  std::unique_ptr<VerilatedFstC> trace_;
#endif
  std::uint64_t cycle_ = 0;
};

// Bits [lo, lo + w) of a Verilator wide signal (VlWide<N>, array of 32-bit words) or of a
// plain integer, as a 64-bit value (w <= 64).
template <class Wide>
std::uint64_t bits_of(const Wide& v, int lo, int w) {
  std::uint64_t r = 0;
  for (int k = 0; k < w; ++k) {
    const int b = lo + k;
    std::uint64_t bit;
    if constexpr (std::is_integral_v<Wide>) {
      bit = (static_cast<std::uint64_t>(v) >> b) & 1u;
    } else {
      bit = (v[b / 32] >> (b % 32)) & 1u;
    }
    r |= bit << k;
  }
  return r;
}
// Sets bits [lo, lo + w) of a wide signal or an integer to `value`.
template <class Wide>
void set_bits(Wide& v, int lo, int w, std::uint64_t value) {
  for (int k = 0; k < w; ++k) {
    const int b = lo + k;
    const std::uint64_t bit = (value >> k) & 1u;
    if constexpr (std::is_integral_v<Wide>) {
      v = static_cast<Wide>((static_cast<std::uint64_t>(v) & ~(1ull << b)) | (bit << b));
    } else {
      v[b / 32] = (v[b / 32] & ~(1u << (b % 32))) | (static_cast<std::uint32_t>(bit) << (b % 32));
    }
  }
}
// Sign-extends the low w bits of x.
inline std::int64_t sext(std::uint64_t x, int w) {
  const std::uint64_t m = 1ull << (w - 1);
  x &= (w == 64) ? ~0ull : ((1ull << w) - 1);
  return static_cast<std::int64_t>((x ^ m) - m);
}

}  // namespace tva::rtl

#endif  // TVA_TESTS_RTL_SIM_HPP
