// Error values of the certified core. Every function that can fail returns one; no exceptions.
#pragma once
#include <cstdint>

namespace dz {

enum class Status : std::uint8_t {
  Ok = 0,
  NonFinite,         // NaN or Inf in an input
  OutOfRange,        // finite but outside the documented domain (negative Tb, q beyond limits...)
  InvalidArgument,   // structurally wrong (bad joint count, empty shape...)
  CapacityExceeded,  // a named capacity in capacities.hpp would be exceeded
  IterationCap,      // a bounded loop reached its cap (treated as unsafe by every caller)
  Degenerate,        // a geometric degeneracy the routine cannot resolve safely
  InternalMismatch,  // two diverse computations disagree beyond their tolerance
};

constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::NonFinite: return "non_finite";
    case Status::OutOfRange: return "out_of_range";
    case Status::InvalidArgument: return "invalid_argument";
    case Status::CapacityExceeded: return "capacity_exceeded";
    case Status::IterationCap: return "iteration_cap";
    case Status::Degenerate: return "degenerate";
    case Status::InternalMismatch: return "internal_mismatch";
  }
  return "unknown";
}

}  // namespace dz
