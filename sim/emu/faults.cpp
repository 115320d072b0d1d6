#include "sim/emu/faults.hpp"

#include <cstdlib>

namespace dz::emu {
namespace {
struct Named {
  const char* name;
  FaultKind kind;
};
const Named kNames[] = {
    {"crc", FaultKind::Crc},           {"repeat", FaultKind::Repeat},
    {"reorder", FaultKind::Reorder},   {"loss", FaultKind::Loss},
    {"delay", FaultKind::Delay},       {"foreign", FaultKind::Foreign},
    {"masquerade", FaultKind::Masquerade}, {"misaddress", FaultKind::Misaddress},
    {"ignore-delta", FaultKind::IgnoreDelta}, {"freeze", FaultKind::Freeze},
    {"blind", FaultKind::Blind},       {"stale", FaultKind::Stale},
};
constexpr std::size_t kReorderBlock = 8;  // more than any configured sequence gap
}  // namespace

bool parse_fault_kind(const std::string& s, FaultKind& k) {
  for (const Named& n : kNames)
    if (s == n.name) {
      k = n.kind;
      return true;
    }
  return false;
}
const char* fault_name(FaultKind k) {
  for (const Named& n : kNames)
    if (n.kind == k) return n.name;
  return "?";
}
bool is_comm_fault(FaultKind k) { return static_cast<int>(k) <= static_cast<int>(FaultKind::Misaddress); }

const FaultWindow* FaultPlan::active(FaultKind kind, double t) const {
  for (const FaultWindow& w : windows)
    if (w.kind == kind && w.active(t)) return &w;
  return nullptr;
}
const FaultWindow* FaultPlan::active_comm(double t) const {
  for (const FaultWindow& w : windows)
    if (is_comm_fault(w.kind) && w.active(t)) return &w;
  return nullptr;
}

bool make_fault_plan(const std::vector<std::string>& kinds, const std::vector<std::string>& at,
                     const std::vector<std::string>& len, const std::function<bool(FaultKind)>& allowed,
                     FaultPlan& plan, std::string& error) {
  if (kinds.size() != at.size() || kinds.size() != len.size()) {
    error = "every --fault needs one --fault-at and one --fault-for";
    return false;
  }
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    FaultWindow w{FaultKind::Crc, 0, 0};
    char* e1 = nullptr;
    char* e2 = nullptr;
    w.at = std::strtod(at[i].c_str(), &e1);
    w.len = std::strtod(len[i].c_str(), &e2);
    if (!parse_fault_kind(kinds[i], w.kind) || !allowed(w.kind)) {
      error = "--fault '" + kinds[i] + "' is not a fault of this emulator";
      return false;
    }
    if (*e1 != '\0' || *e2 != '\0' || !(w.at >= 0) || !(w.len > 0)) {
      error = "--fault-at / --fault-for of '" + kinds[i] + "' must be seconds (at >= 0, for > 0)";
      return false;
    }
    plan.windows.push_back(w);
  }
  return true;
}

void log_fault_edges(const FaultPlan& plan, double t, const FaultWindow*& last, std::FILE* f) {
  const FaultWindow* now = nullptr;
  for (const auto& w : plan.windows)
    if (w.active(t)) now = &w;
  if (now == last) return;
  if (last) std::fprintf(f, "t=%.4f fault %s end\n", t, fault_name(last->kind));
  if (now) std::fprintf(f, "t=%.4f fault %s begin\n", t, fault_name(now->kind));
  last = now;
}

void FaultySender::out(const std::vector<std::uint8_t>& b) {
  if (!b.empty()) (void)link_.send(b.data(), b.size());
  ++sent_;
}

void FaultySender::pump(std::uint64_t mono_us) {
  while (!delayed_.empty() && delayed_.front().first <= mono_us) {
    out(delayed_.front().second);
    delayed_.pop_front();
  }
}

void FaultySender::send(double t, std::uint64_t mono_us, const proto::Header& h, const Encode& enc) {
  std::vector<std::uint8_t> b(proto::kMaxPduBytes);
  auto encode = [&](const proto::Header& hh) {
    b.resize(proto::kMaxPduBytes);
    b.resize(enc(hh, b.data(), b.size()));
  };
  const FaultWindow* w = plan_.active_comm(t);
  if (w == nullptr || w->kind != FaultKind::Reorder) {
    for (auto& r : reorder_) out(r);  // a block cut short by the window's end
    reorder_.clear();
  }
  if (w == nullptr || w->kind != FaultKind::Delay) delay_start_ = -1;
  if (w == nullptr) {
    encode(h);
    last_ = b;
    if (delayed_.empty()) out(b);
    else delayed_.emplace_back(mono_us, b);  // keep the order behind what is still delayed
    return;
  }
  ++altered_;
  proto::Header hh = h;
  switch (w->kind) {
    case FaultKind::Crc:  // one payload bit flipped after sealing: CrcMismatch
      encode(h);
      if (b.size() > proto::kFrameOverhead) b[b.size() / 2] ^= 0x10;
      out(b);
      return;
    case FaultKind::Repeat:  // a stuck transmitter: the PDU before the window, again and again
      out(last_);
      return;
    case FaultKind::Reorder:  // blocks of kReorderBlock PDUs sent in reverse order
      encode(h);
      reorder_.push_back(b);
      if (reorder_.size() == kReorderBlock) {
        for (auto it = reorder_.rbegin(); it != reorder_.rend(); ++it) out(*it);
        reorder_.clear();
      }
      return;
    case FaultKind::Loss:
      ++sent_;
      return;
    case FaultKind::Delay: {  // a queue that grows: each PDU waits half the window's age longer
      if (delay_start_ < 0) delay_start_ = t;
      encode(h);
      const double extra = 0.5 * (t - delay_start_) + 0.005;
      delayed_.emplace_back(mono_us + static_cast<std::uint64_t>(extra * 1e6), b);
      return;
    }
    case FaultKind::Foreign:  // another sender on this connection: its own session and sequence
      hh.session_id = static_cast<std::uint16_t>(h.session_id ^ 0x5A5A);
      if (hh.session_id == 0) hh.session_id = 1;
      hh.sequence = h.sequence + 100000u;
      encode(hh);
      out(b);
      return;
    case FaultKind::Masquerade:  // posing as another connection of this cell
      hh.connection_id = other_link_;
      encode(hh);
      out(b);
      return;
    case FaultKind::Misaddress:  // addressed to another cell
      hh.connection_id = other_cell_;
      encode(hh);
      out(b);
      return;
    default:
      encode(h);
      out(b);
      return;
  }
}

}  // namespace dz::emu
