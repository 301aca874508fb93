// protocol.hpp - THE serial protocol between the plant (host) and the allocator (FPGA board):
// framing, field layout and scaling, status codes, UART timing. Every other link part (the RTL
// UART and codec, their C++ models, the host codec, the line model, the package generator) takes
// its sizes from here; hls/link/README.md documents the same layout for users. The
// UART's own numbers (character format, width and minimum of its clocks-per-bit setting) are
// defined by the UART (hls/uart/uart_format.hpp) and named here; the board clock comes from the
// target (hls/alloc/target.hpp).
//
// Line: UART 8N1 (one start bit, eight data bits LSB first, one stop bit, no parity), idle high.
//
// Frame (both directions), bytes in line order:
//   0        SOF    0xA5
//   1        SEQ    sequence number, chosen by the host; the response echoes its request's
//   2        LEN    payload length in bytes (request 25, long request 34, response 10)
//   3..      PAYLOAD
//   last 2   CRC    CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final XOR)
//                   over SEQ, LEN and PAYLOAD; high byte first
//
// Payload bit packing: fields are packed LSB first into a little-endian bit string (bit b of the
// payload is bit b % 8 of byte b / 8), in the order listed below; unused top bits are 0 on
// transmit and ignored on receive.
//
// Request payload (25 bytes, 199 bits used): the allocator's inputs as the raw patterns of the
// fixed-point request types (hls/alloc/config.hpp, FxRequest), each NARROWED IN RANGE ONLY: the
// LSB on the wire is the request type's LSB, the host saturates a value to the wire range and the
// board sign- or zero-extends it. Inside the wire ranges the link is lossless, so the board's
// torques equal the C simulation's (mpc_csim) bit for bit.
//   field      bits  signed  LSB          wire range          (request type's range)
//   kappa[4]   15    yes     2^-16        +-0.25              (+-8)
//   fz[4]      17    no      2^-4 N       0 .. 8192 N         (0 .. 16384 N)
//   mu         17    no      2^-16        0 .. 2              (0 .. 4)
//   v          16    no      2^-10 m/s    0 .. 64 m/s         (0 .. 256 m/s)
//   mz_ref     18    yes     2^-4 Nm      +-8192 Nm           (+-32768 Nm)
//   tt         20    yes     2^-8 Nm      +-2048 Nm           (same)
// t_prev travels only when the board does not hold it. The board keeps its own previous command
// (the torques of its last solve; zero after reset or a break), and a request of 25 bytes uses
// it. A LONG request (LEN 34) appends t_prev[4] (18 bits each, signed, LSB 2^-8 Nm = TorqueT,
// packed LSB first from byte 25 bit 0) and replaces the board's previous command with it before
// the solve. The host sends the long form whenever the plant's previous torques differ from what
// the board holds: the first request after a break, and after any step where the plant applied
// something else (a fallback after a lost or refused answer).
// DECISION (t_prev on demand): the torque-rate term of the cost needs the torques the plant really
// applied; sending them always would cost 9 bytes per request (83 us at 921,600 baud), sending
// them never would make every step after a fault (and the first) solve a different problem.
//
// DECISION (wire ranges): chosen so that one request frame is 30 bytes: the frames of one loop
// (first request bit to last response bit) take 30 + 15 bytes of 10 bits = 488 us at 921,600
// baud, and the part of the solve that the response's first kBytesDuringSolve bytes do not cover
// comes on top (the loop latency in report.json "link"). The narrowed ranges hold every physical request of this
// vehicle, a spinning wheel saturated: |kappa| <= 0.25 is beyond the tyre's force peak (the slip
// penalty is fully active there; every model saturates the slip to this range,
// allocator.hpp kRequestKappaSat), the heaviest static wheel
// load is 3.7 kN (8192 N is 2.2 times it), 64 m/s is 230 km/h, and the largest yaw moment four
// 500 Nm motors can produce is 4 Te_max d / (2 Re) = 4.9 kNm < 8192 Nm.
//
// Response payload (10 bytes):
//   byte 0      STATUS   bits 1:0 AllocStatus (0 ok, 1 total clamped), bits 3:2 reply code
//                        (ReplyCode below), bits 7:4 0
//   bytes 1..9  tc[4]    18 bits each, signed, LSB 2^-8 Nm (TorqueT), packed LSB first from
//                        byte 1 bit 0; all zero in a refusal
// The board sends SOF, SEQ and LEN while the allocator solves, and STATUS too once the set-up
// has it (hls::setup_cycles() after the request); tc and CRC follow the solve
// (rtl/board/tva_board_top.sv). kBytesDuringSolve counts the bytes that can hide the solve.
#ifndef TVA_HLS_LINK_PROTOCOL_HPP
#define TVA_HLS_LINK_PROTOCOL_HPP

#include <array>
#include <cstdint>

#include "alloc/config.hpp"
#include "alloc/target.hpp"
#include "uart/uart_format.hpp"

namespace tva::hls::link {

// ---------------------------------------------------------------- framing
inline constexpr std::uint8_t kSof = 0xA5;
inline constexpr int kHeaderBytes = 3;  // SOF, SEQ, LEN
inline constexpr int kCrcBytes = 2;
inline constexpr std::uint16_t kCrcPoly = 0x1021;
inline constexpr std::uint16_t kCrcInit = 0xFFFF;

// ---------------------------------------------------------------- request fields
struct WireField {
  int bits;        // width on the wire
  bool is_signed;  // sign-extended (true) or zero-extended (false) to the request type
  int type_width;  // width of the request type it extends to (FxRequest)
};
using Cfg = FxConfig;
inline constexpr WireField kKappaField{15, true, Cfg::KappaT::width};
// The slip field holds exactly the request's saturated slip range (csim_allocator.hpp
// quantise_request, allocator.hpp kRequestKappaSat).
static_assert(Cfg::kappa_sat_raw == (1LL << (kKappaField.bits - 1)) - 1);
inline constexpr WireField kFzField{17, false, Cfg::FzT::width};
inline constexpr WireField kMuField{17, false, Cfg::MuT::width};
inline constexpr WireField kSpeedField{16, false, Cfg::SpeedT::width};
inline constexpr WireField kMzRefField{18, true, Cfg::MzRefT::width};
inline constexpr WireField kTotalField{20, true, Cfg::TotalT::width};
inline constexpr int kRequestBits = kWheels * kKappaField.bits + kWheels * kFzField.bits +
                                    kMuField.bits + kSpeedField.bits + kMzRefField.bits +
                                    kTotalField.bits;
inline constexpr int kRequestPayloadBytes = (kRequestBits + 7) / 8;
inline constexpr int kRequestFrameBytes = kHeaderBytes + kRequestPayloadBytes + kCrcBytes;
static_assert(kRequestBits == 199 && kRequestPayloadBytes == 25 && kRequestFrameBytes == 30);
// The long request: the short payload, then t_prev[4] from byte kRequestPayloadBytes.
inline constexpr int kTprevBits = kWheels * Cfg::TorqueT::width;
inline constexpr int kRequestTprevPayloadBytes = kRequestPayloadBytes + (kTprevBits + 7) / 8;
inline constexpr int kRequestTprevFrameBytes = kHeaderBytes + kRequestTprevPayloadBytes + kCrcBytes;
static_assert(kRequestTprevPayloadBytes == 34 && kRequestTprevFrameBytes == 39);
static_assert(kKappaField.bits <= kKappaField.type_width && kFzField.bits <= kFzField.type_width &&
              kMuField.bits <= kMuField.type_width && kSpeedField.bits <= kSpeedField.type_width &&
              kMzRefField.bits <= kMzRefField.type_width &&
              kTotalField.bits == kTotalField.type_width);
// The wire covers what validate() admits for the total torque (4 Te_max) and mu (kRequestMuMax).
static_assert(cfg::pow2(kTotalField.bits - 1 - Cfg::torque_frac_bits) > 4.0 * kVp.te_max);

// ---------------------------------------------------------------- response fields
enum class ReplyCode : std::uint8_t {
  kSolved = 0,   // tc holds the solve's torques
  kRefused = 1,  // a request arrived while a solve or its response was in progress; tc = 0
};
inline constexpr int kStatusBytes = 1;
inline constexpr int kAllocStatusBits = Cfg::StatusT::width;  // STATUS bits 1:0
inline constexpr int kReplyShift = 2;                          // STATUS bits 3:2
inline constexpr int kTorqueBits = Cfg::TorqueT::width;        // 18
inline constexpr int kResponseBits = 8 * kStatusBytes + kWheels * kTorqueBits;
inline constexpr int kResponsePayloadBytes = (kResponseBits + 7) / 8;
inline constexpr int kResponseFrameBytes = kHeaderBytes + kResponsePayloadBytes + kCrcBytes;
static_assert(kResponsePayloadBytes == 10 && kResponseFrameBytes == 15);
inline constexpr int kBytesDuringSolve = kHeaderBytes + kStatusBytes;
static_assert(kAllocStatusBits <= kReplyShift);

// ---------------------------------------------------------------- UART timing (board: 50 MHz)
inline constexpr long long kBoardClockHz = target::kClockHz;
inline constexpr int kBitsPerChar = uart::kCharBits;  // 8N1
// Clocks per bit, rounded to nearest: 434 at 115,200 baud (+0.01 %), 54 at 921,600 (+0.47 %).
constexpr int clocks_per_bit(long long baud) {
  return static_cast<int>((kBoardClockHz + baud / 2) / baud);
}
inline constexpr long long kBaudSlow = 115'200;
inline constexpr long long kBaudFast = 921'600;
inline constexpr int kClocksPerBitSlow = clocks_per_bit(kBaudSlow);
inline constexpr int kClocksPerBitFast = clocks_per_bit(kBaudFast);
// Third setting of the board's baud switch: 3,000,000 baud (17 clocks, -1.96 %), the top rate of
// common USB-serial bridges (FT232R). Used for bring-up and to push large fault campaigns through
// the simulated board quickly (tb/link, tva_link_faults).
inline constexpr long long kBaudBringUp = 3'000'000;
inline constexpr int kClocksPerBitBringUp = clocks_per_bit(kBaudBringUp);
// Fourth setting: 6,250,000 baud, the UART's fastest, for board-to-board links and for the fault
// campaigns (tva_link_faults): the fewest clocks per bit of the four settings, the UART's limit
// kMinClocksPerBit (8).
inline constexpr long long kBaudMax = 6'250'000;
inline constexpr int kClocksPerBitMin = clocks_per_bit(kBaudMax);
static_assert(kClocksPerBitSlow == 434 && kClocksPerBitFast == 54 && kClocksPerBitBringUp == 17);
// Width of a clocks-per-bit setting on the UART's ports (up to 65,535: 763 baud at 50 MHz) and
// the smallest setting the UART supports.
inline constexpr int kClocksPerBitWidth = uart::kClocksPerBitWidth;
inline constexpr int kMinClocksPerBit = uart::kMinClocksPerBit;
static_assert(kClocksPerBitMin == kMinClocksPerBit);

// ---------------------------------------------------------------- header byte positions
// Positions of the header bytes in a frame (the line order listed at the top of this file); the
// payload follows at kHeaderBytes, the CRC after it, high byte first.
inline constexpr int kSofIndex = 0;
inline constexpr int kSeqIndex = 1;
inline constexpr int kLenIndex = 2;
static_assert(kLenIndex + 1 == kHeaderBytes);
static_assert(kSofIndex == 0 && kSeqIndex == kSofIndex + 1,
              "the CRC covers every byte after SOF (SEQ, LEN, PAYLOAD)");

// ---------------------------------------------------------------- board (rtl/board)
// Baud switch baud_sel_i[1:0]: 0 = kBaudSlow, 1 = kBaudFast, 2 = kBaudBringUp, 3 = kBaudMax.
// LEDs hold each event for 2^kLedHoldBits clocks (84 ms at 50 MHz), so one solve
// (hls::solve_cycles() clocks, well under a millisecond) is visible.
inline constexpr int kLedHoldBits = 22;

}  // namespace tva::hls::link

#endif  // TVA_HLS_LINK_PROTOCOL_HPP
