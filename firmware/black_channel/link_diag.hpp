// Copies a receiver's counters into a Diagnostics link block (docs/protocol.md section 6).
#pragma once
#include <cstddef>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/diagnostics.hpp"

namespace dz::bc {

inline void fill_link_diag(const LinkRx& rx, proto::LinkDiag& out) {
  out.lost = rx.lost;
  out.watchdog_expiries = rx.watchdog_expiries;
  for (std::size_t i = 0; i < proto::kRejectSlots; ++i) {  // bound: kRejectSlots
    out.counters[i] = rx.counters.n[i];
  }
}

}  // namespace dz::bc
