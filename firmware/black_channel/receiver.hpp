// Black-channel receiver (docs/protocol.md section 8), one LinkRx per connection, table-driven
// in the style of opendbc's rx checks: a LinkConfig per expected connection (ID, PDU type,
// watchdog, sequence and delay bounds) and a LinkRx holding its state (session, last accepted
// sequence and timestamps, last-good time, counters). Time is passed in (now_us, the
// receiver's monotonic microseconds); nothing here reads a clock.
//
// receive() applies, in order: the length bound of the link's type, frame checks (pdu.hpp), connection ID, PDU type, watchdog,
// session, sequence, timestamp and delay, payload checks; only a PDU that passes all of them
// updates the state. Every outcome increments exactly one counter slot (slot 0: accepted).
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/reject.hpp"

namespace dz::bc {

using proto::FrameView;
using proto::Header;
using proto::PduType;
using proto::Reject;
using proto::RejectCounters;

struct LinkConfig {
  std::uint16_t connection_id = 0;      // expected connection ID (non-zero)
  PduType type = PduType::RobotState;   // the only PDU type this connection carries
  std::uint32_t watchdog_us = 0;        // max age of the last accepted PDU
  std::uint32_t max_sequence_gap = 1;   // largest accepted step (1: no loss tolerated)
  std::uint32_t max_delay_growth_us = 0;  // bound of the transit delay above its minimum
  std::uint32_t clock_drift_ppm = 0;    // allowed relative drift of the two clocks
};

enum class LinkState : std::uint8_t {
  Unsynced = 0,  // nothing accepted yet: the first valid PDU synchronises
  Alive = 1,     // last accepted PDU younger than the watchdog
  Expired = 2,   // watchdog expired: resynchronises on another session or a later sequence
};

struct LinkRx {
  LinkConfig cfg;
  LinkState state = LinkState::Unsynced;
  std::uint16_t session = 0;
  std::uint32_t last_seq = 0;
  std::uint32_t last_ts = 0;        // sender timestamp of the last accepted PDU
  std::uint64_t last_good_us = 0;   // receiver time of the last accepted PDU
  std::uint64_t delay_excess_ns = 0;  // transit delay above the smallest seen since sync
  RejectCounters counters;          // [0] accepted, [r] rejected with reason r
  std::uint32_t lost = 0;           // PDUs missing inside accepted gaps
  std::uint32_t watchdog_expiries = 0;

  explicit LinkRx(const LinkConfig& c = LinkConfig{}) : cfg(c) {}

  // Watchdog: Alive -> Expired once the last accepted PDU is older than watchdog_us.
  void poll(std::uint64_t now_us) {
    if (state == LinkState::Alive && now_us - last_good_us > cfg.watchdog_us) {
      state = LinkState::Expired;
      if (watchdog_expiries != 0xFFFFFFFFu) ++watchdog_expiries;
    }
  }
  // True while the data of the last accepted PDU may be used.
  bool alive(std::uint64_t now_us) {
    poll(now_us);
    return state == LinkState::Alive;
  }

  // Header checks against this link's state (no state change). *gap receives the step.
  Reject check(const Header& h, std::uint64_t now_us, std::uint32_t* gap,
               std::uint64_t* excess_ns) const {
    *gap = 0;
    *excess_ns = 0;
    if (h.connection_id != cfg.connection_id) return Reject::WrongConnection;
    if (h.type != cfg.type) return Reject::WrongType;
    if (state == LinkState::Unsynced) return Reject::None;
    const std::uint32_t step = h.sequence - last_seq;  // modulo 2^32
    if (state == LinkState::Expired) {
      // Resynchronise: a new session (the peer restarted), or the same one moving forwards.
      if (h.session_id != session) return Reject::None;
      if (step == 0) return Reject::Repeated;
      if (step >= 0x80000000u) return Reject::OutOfOrder;
      if (h.timestamp_us - last_ts >= 0x80000000u) return Reject::TimestampBackwards;
      return Reject::None;
    }
    if (h.session_id != session) return Reject::SessionChange;
    if (step == 0) return Reject::Repeated;
    if (step >= 0x80000000u) return Reject::OutOfOrder;
    if (step > cfg.max_sequence_gap) return Reject::SequenceJump;
    const std::uint32_t dts = h.timestamp_us - last_ts;  // sender's elapsed time, modulo 2^32
    if (dts >= 0x80000000u) return Reject::TimestampBackwards;
    // Delay growth: (receiver elapsed - sender elapsed) accumulates the change of transit
    // delay; the drift allowance absorbs the clocks' rate difference; 0 is the new minimum.
    // In nanoseconds, so that a 200 ppm allowance over a 2 ms cycle (400 ns) is not truncated.
    const std::uint64_t dnow_ns = (now_us - last_good_us) * 1000u;
    const std::uint64_t drift_ns = (now_us - last_good_us) * cfg.clock_drift_ppm / 1000u;
    const std::uint64_t grow = delay_excess_ns + dnow_ns;
    const std::uint64_t shrink = static_cast<std::uint64_t>(dts) * 1000u + drift_ns;
    *excess_ns = grow > shrink ? grow - shrink : 0;
    if (*excess_ns > static_cast<std::uint64_t>(cfg.max_delay_growth_us) * 1000u) return Reject::Delay;
    *gap = step;
    return Reject::None;
  }

  void commit(const Header& h, std::uint64_t now_us, std::uint32_t gap, std::uint64_t excess_ns) {
    if (state == LinkState::Alive && gap > 1) {
      const std::uint32_t missing = gap - 1;
      lost = (0xFFFFFFFFu - lost < missing) ? 0xFFFFFFFFu : lost + missing;
    }
    state = LinkState::Alive;
    session = h.session_id;
    last_seq = h.sequence;
    last_ts = h.timestamp_us;
    last_good_us = now_us;
    delay_excess_ns = excess_ns;
  }
};

// Receives one PDU of type T on `link`. On Reject::None, `out` and `h` hold the PDU; on any
// other value they may hold partial data and must not be used.
template <class T>
Reject receive(LinkRx& link, const std::uint8_t* bytes, std::size_t n, std::uint64_t now_us,
               Header& h, T& out) {
  link.poll(now_us);
  Reject r = Reject::None;
  std::uint32_t gap = 0;
  std::uint64_t excess = 0;
  // Longer than this link's PDU type: refused before any CRC work (bounded cost per call).
  const bool too_long = n > proto::max_frame_bytes(link.cfg.type);
  const FrameView f = too_long ? FrameView{Reject::TooLong, {}, nullptr, 0}
                               : proto::parse_frame(bytes, n);
  r = f.reason;
  if (r == Reject::None) r = link.check(f.header, now_us, &gap, &excess);
  if (r == Reject::None && f.header.type != T::kType) r = Reject::WrongType;
  if (r == Reject::None) r = proto::decode_payload(f.payload, f.payload_length, out);
  link.counters.count(r);
  if (r != Reject::None) return r;
  h = f.header;
  link.commit(h, now_us, gap, excess);
  return Reject::None;
}

// A table of links, routed by connection ID (opendbc: a list of rx checks per message).
// A PDU that matches no entry counts in `unrouted` under its reason (WrongConnection, or the
// frame check that failed before the ID could be trusted).
template <std::size_t N>
struct RxTable {
  LinkRx links[N];
  RejectCounters unrouted;

  // The link the PDU is addressed to, or nullptr (then counted in `unrouted`).
  LinkRx* route(const std::uint8_t* bytes, std::size_t n) {
    const FrameView f = proto::parse_frame(bytes, n);
    if (f.reason != Reject::None) {
      unrouted.count(f.reason);
      return nullptr;
    }
    for (std::size_t i = 0; i < N; ++i) {  // bound: N table entries
      if (links[i].cfg.connection_id == f.header.connection_id) return &links[i];
    }
    unrouted.count(Reject::WrongConnection);
    return nullptr;
  }
  void poll(std::uint64_t now_us) {
    for (std::size_t i = 0; i < N; ++i) links[i].poll(now_us);  // bound: N table entries
  }
};

// Feedback through the echoed sequence (section 8.3): the peer's echo of our last sent
// sequence must lag it by at most max_lag PDUs (and never be ahead of it).
constexpr bool echo_fresh(std::uint32_t echoed, std::uint32_t last_sent, std::uint32_t max_lag) {
  const std::uint32_t lag = last_sent - echoed;  // modulo 2^32
  return lag <= max_lag;
}

// Sender side of one connection: fills the header (sequence +1 per PDU, wrapping).
struct LinkTx {
  std::uint16_t connection_id = 0;
  std::uint16_t session_id = 0;  // non-zero, drawn again at every start-up (e.g. hardware RNG)
  std::uint32_t next_seq = 1;

  Header next(std::uint32_t timestamp_us) {
    Header h;
    h.connection_id = connection_id;
    h.session_id = session_id;
    h.sequence = next_seq++;
    h.timestamp_us = timestamp_us;
    return h;
  }
};

}  // namespace dz::bc
