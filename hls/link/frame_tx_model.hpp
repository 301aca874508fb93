// frame_tx_model.hpp - cycle-accurate model of the board's frame encoder rtl/link/tva_frame_tx.sv:
// the specification the RTL equals at every clock edge (tests/rtl/link).
//
// Clocking model (as hls/rng): one call of clock() is one rising edge; it samples the inputs and
// returns the outputs after that edge. Every output is a function of registers only (no path
// from an input to an output in the same cycle). reset() is the asynchronous reset.
//
// Behaviour. One output register (byte, valid) feeds the byte sink with valid/ready: a byte is
// handed over at an edge where byte_valid && byte_ready; a new byte is loaded only into an empty
// register, so the encoder sends at most one byte per two clocks (the UART needs 10 bit times per
// byte: 540 clocks at 921,600 baud).
//   ready     = idle and the output register empty (every byte of the last frame handed over)
//   start     (taken when ready): seq is stored, SOF is loaded at the same edge, the CRC register
//             starts at kCrcInit; then SEQ and LEN follow as soon as the register empties, without
//             waiting for the payload (the board starts its response while the allocator solves)
//   pay_ready = payload phase and the output register empty; a payload byte is taken at an edge
//             with pay_valid && pay_ready, loaded at that edge and folded into the CRC; after P
//             payload bytes come CRC high, CRC low, then idle. Payload offered outside the payload
//             phase is not taken (pay_ready = 0).
// Frame bytes: exactly encode_frame(seq, payload) (frame.hpp). Reset: idle, register empty,
// byte = 0.
//
// `crc_init` exists for the benches only (a deliberately wrong specification must be caught).
#ifndef TVA_HLS_LINK_FRAME_TX_MODEL_HPP
#define TVA_HLS_LINK_FRAME_TX_MODEL_HPP

#include <cstdint>

#include "link/crc16.hpp"
#include "link/protocol.hpp"

namespace tva::hls::link {

struct FrameTxIn {
  bool start = false;
  std::uint8_t seq = 0;
  bool pay_valid = false;
  std::uint8_t pay = 0;
  bool byte_ready = false;
};

struct FrameTxOut {
  bool ready = true;
  bool pay_ready = false;
  bool byte_valid = false;
  std::uint8_t byte = 0;
};

template <int P>
class FrameTxModelT {
 public:
  static_assert(P >= 1 && P <= 255, "LEN is one byte");
  static constexpr int kPayloadBytes = P;
  static constexpr int kFrameBytes = kHeaderBytes + P + kCrcBytes;
  // The encoder's states (tva_frame_tx.sv state_e, same order): the byte the output register
  // loads next.
  enum class State : std::uint8_t { kIdle, kSeq, kLen, kPay, kCrcHi, kCrcLo };

  explicit FrameTxModelT(std::uint16_t crc_init = kCrcInit) : crc_init_(crc_init) {}

  void reset() {
    state_ = State::kIdle;
    valid_ = false;
    byte_ = 0;
    count_ = 0;
  }

  // One rising edge.
  FrameTxOut clock(const FrameTxIn& in) {
    bool load = false;
    std::uint8_t next = byte_;
    const bool empty = !valid_;
    switch (state_) {
      case State::kIdle:
        if (in.start && empty) {
          load = true;
          next = kSof;
          seq_ = in.seq;
          crc_ = crc_init_;
          state_ = State::kSeq;
        }
        break;
      case State::kSeq:
        if (empty) {
          load = true;
          next = seq_;
          crc_ = crc16_step(crc_, seq_);
          state_ = State::kLen;
        }
        break;
      case State::kLen:
        if (empty) {
          load = true;
          next = static_cast<std::uint8_t>(P);
          crc_ = crc16_step(crc_, next);
          count_ = 0;
          state_ = State::kPay;
        }
        break;
      case State::kPay:
        if (empty && in.pay_valid) {
          load = true;
          next = in.pay;
          crc_ = crc16_step(crc_, in.pay);
          if (count_ == P - 1) state_ = State::kCrcHi;
          ++count_;
        }
        break;
      case State::kCrcHi:
        if (empty) {
          load = true;
          next = static_cast<std::uint8_t>(crc_ >> 8);
          state_ = State::kCrcLo;
        }
        break;
      case State::kCrcLo:
        if (empty) {
          load = true;
          next = static_cast<std::uint8_t>(crc_ & 0xFFu);
          state_ = State::kIdle;
        }
        break;
    }
    valid_ = valid_ ? !in.byte_ready : load;
    byte_ = next;
    return out();
  }

  FrameTxOut out() const {
    FrameTxOut o;
    o.ready = state_ == State::kIdle && !valid_;
    o.pay_ready = state_ == State::kPay && !valid_;
    o.byte_valid = valid_;
    o.byte = byte_;
    return o;
  }
  State state() const { return state_; }

 private:
  std::uint16_t crc_init_;
  State state_ = State::kIdle;
  bool valid_ = false;
  std::uint8_t byte_ = 0;
  std::uint8_t seq_ = 0;
  std::uint16_t crc_ = 0;
  int count_ = 0;
};

using FrameTxModel = FrameTxModelT<kResponsePayloadBytes>;  // the board's response encoder

}  // namespace tva::hls::link

#endif  // TVA_HLS_LINK_FRAME_TX_MODEL_HPP
