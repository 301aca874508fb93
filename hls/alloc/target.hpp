// target.hpp - the FPGA the design is built for and the resource budget it is held to: the one
// source of the device name, its capacities and the budget. rtl/gen writes them into
// build/rtl/generated/tva_target.tcl (Quartus project, SDC, Catapult directives) and
// tva_target.json (the synthesis table, scripts/synth/).
//
// Device: the paper's Altera Stratix III EP3SL150F1152C2 (speed grade 2, 1152-pin FBGA) at the
// paper's 50 MHz. Quartus II 13.1 is the last release that supports Stratix III.
// Capacities: Stratix III Device Handbook, vol. 1, table 1-1 (EP3SL150): 56,800 ALMs (two
// combinational ALUTs and two registers each), 355 M9K and 16 M144K blocks (5,499 Kbit of block
// RAM; MLABs not counted), 48 DSP blocks of eight 18x18 multipliers (384).
// Budget (the project's, far below the device): the allocator core tva_pso_mpc in at most 20,000
// six-input LUTs and 64 18x18 multipliers, so that it fits a mid-size FPGA with room to spare.
#ifndef TVA_HLS_ALLOC_TARGET_HPP
#define TVA_HLS_ALLOC_TARGET_HPP

#include <string_view>

namespace tva::hls::target {

inline constexpr std::string_view kFamily = "Stratix III";
inline constexpr std::string_view kDevice = "EP3SL150F1152C2";
inline constexpr std::string_view kQuartusVersion = "13.1";
// The board clock (the paper's 50 MHz): the design's clock and the UART's time base
// (hls/link/protocol.hpp kBoardClockHz).
inline constexpr long long kClockHz = 50'000'000;

inline constexpr long long kAlms = 56'800;
inline constexpr long long kAluts = 2 * kAlms;
inline constexpr long long kRegisters = 2 * kAlms;
inline constexpr long long kM9kBlocks = 355;
inline constexpr long long kM144kBlocks = 16;
inline constexpr long long kBlockRamBits = kM9kBlocks * 9 * 1024 + kM144kBlocks * 144 * 1024;
inline constexpr long long kDspBlocks = 48;
inline constexpr long long kMul18 = 8 * kDspBlocks;
static_assert(kBlockRamBits == 5'499LL * 1024 && kMul18 == 384);

inline constexpr long long kBudgetLut6 = 20'000;
inline constexpr long long kBudgetMul18 = 64;

// The paper's Table 3 (PSO-v1 on this device at 50 MHz), for the report's comparison.
inline constexpr long long kPaperCycles = 344'741;
inline constexpr double kPaperTimeMs = 6.894820;
inline constexpr double kPaperSlackNs = 0.61;
inline constexpr long long kPaperLuts = 62'939;

}  // namespace tva::hls::target

#endif  // TVA_HLS_ALLOC_TARGET_HPP
