#include "sim/baselines/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "safety/kinematics/wire_model.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"

namespace dz::sim {
namespace {

BaselineResult fail(Status st) {
  BaselineResult r;
  r.status = st == Status::Ok ? Status::InternalMismatch : st;
  return r;
}

BaselineResult ok(double delta, int limiting_link) {
  BaselineResult r;
  r.status = Status::Ok;
  r.delta = delta;
  r.limiting_link = limiting_link;
  return r;
}

BrakingPolicy<double> braking_of(Method m, const Chain& chain, const BaselineParams& prm) {
  BrakingPolicy<double> b;
  b.Tb = prm.Tb;
  b.Tr = 0.0;  // the paper's study: no reaction time (Section IV)
  if (m == Method::PA) {
    b.mode = BrakingPolicy<double>::Adaptive;
    b.n_joints = chain.n_joints;
    for (std::size_t i = 0; i < chain.n_joints; ++i) b.qdd_max[i] = prm.qdd_max[i];
  }
  return b;
}

double segment_distance(const LinkState<double>& l, const V3& p) {
  double d2 = 0;
  (void)cf_detail::segment_closest(l.r_a, l.r_b, p, d2);
  return std::sqrt(d2);
}

// Q(s) = (r_o - r_s) . v_s at s = 0 and s = 1.
void endpoint_q(const LinkState<double>& l, const V3& p, double& q0, double& q1) {
  q0 = (p - l.r_a).dot(l.v_a);
  q1 = (p - l.r_b).dot(l.v_b);
}

}  // namespace

Status links_of(const Chain& chain, const JV& q, const JV& qd_n, LinkState<double> (&links)[kMaxJoints + 1],
                std::size_t& nl) {
  Status st = check_joint_limits(chain, q, qd_n);
  if (st != Status::Ok) return st;
  WireModel<double, kMaxJoints> w;
  st = wire_model(chain, q, qd_n, w);
  if (st != Status::Ok) return st;
  return link_states(w, links, nl);
}

const char* method_name(Method m) {
  switch (m) {
    case Method::P: return "p";
    case Method::PA: return "pa";
    case Method::Z: return "Z";
    case Method::C: return "C";
  }
  return "?";
}

double zanchettin_link_delta(const LinkState<double>& l, const V3& p, double Tb) {
  const double d = segment_distance(l, p);
  double q0 = 0, q1 = 0;
  endpoint_q(l, p, q0, q1);
  const double qmax = std::max(q0, q1);
  if (!(qmax > 0)) return 1.0;  // both constraints inactive (the point is not approached)
  if (!(d > 0)) return 0.0;     // contact
  return std::clamp(d * d / (Tb * qmax), 0.0, 1.0);  // eq. 8 with qd = delta qd_n
}

double costanzo_map(double d_sep, double S, double nu) {
  if (!(S > 0)) return 1.0;  // link at rest: no braking distance
  if (d_sep <= S) return 0.0;
  if (d_sep >= nu * S) return 1.0;
  const double x = (d_sep - S) / ((nu - 1.0) * S);
  return x * x * (3.0 - 2.0 * x);  // Fig. 8: C1 cubic between the breakpoints
}

double costanzo_link_delta(const LinkState<double>& l, double d_sep, double Tb,
                           const CostanzoParams& c, double speed_scale) {
  const double vmax = std::max(l.v_a.norm(), l.v_b.norm());
  return costanzo_map(d_sep, speed_scale * c.b_factor * vmax * Tb, c.nu);
}

double costanzo_delta_at(const LinkState<double>& l, double d_sep, const BaselineParams& prm) {
  const double di = costanzo_link_delta(l, d_sep, prm.Tb, prm.costanzo);
  if (prm.costanzo.speed != CostanzoSpeed::Scaled || !(di < 1.0)) return di;
  // Largest delta with delta <= map(d, delta S^n): g(delta) = map(d, delta S^n) - delta is
  // decreasing (map is non-increasing in S), so bisect on its sign; lo stays feasible.
  double lo = di, hi = 1.0;
  for (int k = 0; k < kCostanzoBisection; ++k) {  // bound: kCostanzoBisection
    const double mid = 0.5 * (lo + hi);
    if (costanzo_link_delta(l, d_sep, prm.Tb, prm.costanzo, mid) >= mid) lo = mid;
    else hi = mid;
  }
  return lo;
}

BaselineResult search_delta(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                            const ObstacleSet<double>& set, const BaselineParams& prm) {
  if (m != Method::P && m != Method::PA) return fail(Status::InvalidArgument);
  SearchConfig<double> cfg;
  cfg.method = ZoneMethod::Analytic;
  cfg.narrow = NarrowPhase::ClosedForm;  // points; triangles always go through GJK
  cfg.tolerance = prm.tolerance;
  cfg.braking = braking_of(m, chain, prm);
  cfg.compute_separation = false;
  cfg.exact_per_link = false;
  const DeltaResult<double> r = delta_search(chain, q, qd_n, set, cfg);
  return r.status == Status::Ok ? ok(r.delta, r.limiting_link) : fail(r.status);
}

BaselineResult method_delta(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                            const std::vector<V3>& points, const BaselineParams& prm) {
  if (points.size() > kMaxShapes) return fail(Status::CapacityExceeded);
  if (m == Method::P || m == Method::PA) {
    // One set per thread: ObstacleSet holds kMaxShapes entries (too large for every call's stack).
    thread_local std::unique_ptr<ObstacleSet<double>> set;
    if (!set) set = std::make_unique<ObstacleSet<double>>();
    set->clear();
    for (const V3& p : points) {
      const Status st = set->add_point(p);
      if (st != Status::Ok) return fail(st);
    }
    return search_delta(m, chain, q, qd_n, *set, prm);
  }
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  const Status st = links_of(chain, q, qd_n, links, nl);
  if (st != Status::Ok) return fail(st);
  BaselineResult out = ok(1.0, -1);
  for (std::size_t i = 0; i < nl; ++i) {
    if (!link_moves(links[i], 0.0)) continue;
    double di = 1.0;
    if (m == Method::Z) {
      for (const V3& p : points) di = std::min(di, zanchettin_link_delta(links[i], p, prm.Tb));
    } else {
      double d_sep = std::numeric_limits<double>::infinity();
      for (const V3& p : points) d_sep = std::min(d_sep, segment_distance(links[i], p));
      di = costanzo_delta_at(links[i], d_sep, prm);
    }
    if (di < out.delta) {
      out.delta = di;
      out.limiting_link = int(i);
    }
  }
  return out;
}

BaselineResult referee_delta(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                             const std::vector<V3>& points, const BaselineParams& prm) {
  // Sound pruning (speed only): a point at distance >= T(1) v_max from every link satisfies
  // |r_os|^2 >= T |r_os| |v_s| >= T r_os . v_s for all s, so its product bound K >= T(1) and it
  // cannot lower delta* below 1 (closed_form.hpp). The others go to the core's closed form, in
  // chunks of kMaxShapes (delta* of a union is the min over its parts), so any number of points
  // (e.g. a triangle mesh sampled densely) is accepted.
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  const Status ls = links_of(chain, q, qd_n, links, nl);
  if (ls != Status::Ok) return fail(ls);
  const double T1 = m == Method::PA ? adaptive_tb(qd_n, chain.n_joints, prm) : prm.Tb;
  thread_local std::vector<V3> near;
  near.clear();
  for (const V3& p : points) {
    for (std::size_t i = 0; i < nl; ++i) {
      const double reach = T1 * std::max(links[i].v_a.norm(), links[i].v_b.norm());
      if (segment_distance(links[i], p) < reach * (1 + 1e-6) + 1e-9) {
        near.push_back(p);
        break;
      }
    }
  }
  BaselineResult out;
  std::size_t k = 0;
  do {  // bound: near.size() / kMaxShapes + 1 chunks (at least one, for an empty set)
    ClosedFormObstacles<double> obs;
    obs.points = near.data() + k;
    obs.n_points = std::min(kMaxShapes, near.size() - k);
    const ClosedFormResult<double> r =
        closed_form_delta(chain, q, qd_n, obs, braking_of(m, chain, prm));
    if (r.status != Status::Ok) return fail(r.status);
    if (k == 0 || r.delta < out.delta) out = ok(r.delta, r.limiting_link);
    k += obs.n_points;
  } while (k < near.size());
  return out;
}

double adaptive_tb(const JV& qd, std::size_t n_joints, const BaselineParams& prm) {
  double m = 0;
  for (std::size_t i = 0; i < n_joints; ++i)
    m = std::max(m, std::fabs(qd[Eigen::Index(i)]) / prm.qdd_max[i]);  // eq. 14
  return m;
}

bool in_zone_p(const LinkState<double>& l, double T, const V3& x) {
  // f(s) = |r_oa - s r_ba|^2 - T (r_oa - s r_ba) . (v_a + s v_ba) = a s^2 + b s + c  (eq. 3)
  const V3 roa = x - l.r_a, rba = l.r_b - l.r_a, vba = l.v_b - l.v_a;
  const double a = rba.squaredNorm() + T * rba.dot(vba);
  const double b = -2.0 * roa.dot(rba) - T * (roa.dot(vba) - rba.dot(l.v_a));
  const double c = roa.squaredNorm() - T * roa.dot(l.v_a);
  double fmin = std::min(c, a + b + c);
  if (a > 0) {
    const double s = -b / (2.0 * a);
    if (s > 0 && s < 1) fmin = std::min(fmin, c - b * b / (4.0 * a));
  }
  return fmin < 0;
}

bool in_zone_Z(const LinkState<double>& l, double Tb, const V3& x) {
  double q0 = 0, q1 = 0;
  endpoint_q(l, x, q0, q1);
  const double qmax = std::max(q0, q1);
  if (!(qmax > 0)) return false;
  const double d = segment_distance(l, x);
  return d * d < Tb * qmax;
}

double scalera_radius(const LinkState<double>& l, double T, double b_factor) {
  return b_factor * std::max(l.v_a.norm(), l.v_b.norm()) * T;
}

bool in_zone_S(const LinkState<double>& l, double radius, const V3& x) {
  return segment_distance(l, x) < radius;
}

double zanchettin_extent(const LinkState<double>& l, double Tb) {
  // |r_o - r_a| <= d + L, so Q <= v (d + L): d^2 < Tb v (d + L) bounds d.
  const double v = std::max(l.v_a.norm(), l.v_b.norm()), L = (l.r_b - l.r_a).norm();
  const double k = Tb * v;
  return 0.5 * (k + std::sqrt(k * k + 4.0 * k * L));
}

}  // namespace dz::sim
