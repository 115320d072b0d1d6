// `dz check` method sampled_libccd: the paper's pipeline (sampled convex hull SampledHull200 of
// the danger zone + a general-purpose GJK, libccd's ccdGJKIntersect through sim/lib/ccd_adapter)
// as the collision predicate inside the same bounded bisection of the certified δ-search
// (dz::delta_search_with / CustomZone). Host only. Fail safe: a hull that fails to build, an
// obstacle index out of range, or libccd reaching its iteration cap (the adapter's
// cap_reached) all count as collision.
#pragma once
#include <cstdint>
#include <memory>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/search/obstacle_set.hpp"
#include "sim/lib/ccd_adapter.hpp"

namespace dz::sim {

template <class S>
class LibccdSampledCollider {
 public:
  explicit LibccdSampledCollider(const ObstacleSet<S>& set) : set_(set) {}

  // True = collision. The hull is rebuilt only when the zone changes (one bisection step
  // tests the same zone against every obstacle).
  bool collides(const DangerZone<S>& z, std::size_t j) {
    if (!same_zone(z)) {
      hull_ok_ = hull_->build(z) == Status::Ok;
      last_ = z;
      have_last_ = true;
    }
    if (!hull_ok_ || j >= set_.size()) return true;
    const CcdResult r = ccd_intersect_gjk(*hull_, ObstacleView<S>{&set_, j});
    support_calls_ += r.support_calls;
    return r.collides || r.cap_reached;
  }

  void reset_counters() { support_calls_ = 0; }
  // Support calls (hull + obstacle) libccd made since the last reset.
  std::uint32_t support_calls() const { return support_calls_; }

 private:
  bool same_zone(const DangerZone<S>& z) const {
    return have_last_ && z.o_a == last_.o_a && z.o_b == last_.o_b && z.R_a == last_.R_a &&
           z.R_b == last_.R_b;
  }

  const ObstacleSet<S>& set_;
  std::unique_ptr<SampledHull200<S>> hull_{std::make_unique<SampledHull200<S>>()};
  DangerZone<S> last_{};
  bool have_last_{false};
  bool hull_ok_{false};
  std::uint32_t support_calls_{0};
};

}  // namespace dz::sim
