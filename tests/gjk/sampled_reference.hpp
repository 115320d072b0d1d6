// Brute-force reference for pairs without a closed form (triangles, polytopes, zone pairs):
// an interval [L, U] that contains the signed distance sd(A, B) (negative = overlap depth).
//  * L: sd = max over unit u of gap(u) = -h_A(u) - h_B(-u) (separating-axis form), so every
//    direction gives a certified lower bound; we take the best of a Fibonacci set, the centre
//    line and caller-supplied directions, refined by a shrinking random local search.
//  * U: if x is in A and in B with balls of radius rho_A, rho_B around x inside them, then
//    gap(u) <= -(rho_A + rho_B) for every u, so sd <= -(rho_A + rho_B). Candidate points are
//    interior points of either shape by construction and points on the centre segment;
//    rho comes from exact point-depths (sphere, capsule, zone lower bound, polytope H-rep).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tests/gjk/reference.hpp"
#include "tests/gjk/shape_zoo.hpp"

namespace ref {

// Support value h(u) = max over the shape of u.x, from each shape's definition by brute force (a
// maximum over its defining points plus its radius for unit u), never the shapes' own support():
// the reference must not share code with what it checks. Point p; sphere c + r; capsule the
// better end plus r; triangle and polytope the best vertex (every vertex, in order); zone
// conv(B_a U B_b): the better of its two balls.
inline double h(const zoo::Shape<double>& x, const V& u) {
  const double len = u.norm();
  auto ball = [&](const V& c, double r) { return u.dot(c) + r * len; };
  switch (x.kind) {
    case zoo::Kind::Point: return u.dot(x.p.p);
    case zoo::Kind::Sphere: return ball(x.s.c, x.s.r);
    case zoo::Kind::Capsule: return std::max(ball(x.c.a, x.c.r), ball(x.c.b, x.c.r));
    case zoo::Kind::Triangle:
      return std::max(u.dot(x.t.v[0]), std::max(u.dot(x.t.v[1]), u.dot(x.t.v[2])));
    case zoo::Kind::Polytope: {
      double m = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < x.poly.n; ++i) m = std::max(m, u.dot(x.poly.v[i]));
      return m;
    }
    case zoo::Kind::Zone: break;
  }
  return std::max(ball(x.z.o_a, x.z.R_a), ball(x.z.o_b, x.z.R_b));
}
inline V center(const zoo::Shape<double>& x) {
  return zoo::visit(x, [&](const auto& s) { return V(s.center()); });
}
inline double gap(const zoo::Shape<double>& a, const zoo::Shape<double>& b, const V& u) {
  return -h(a, u) - h(b, -u);
}

inline double lower_bound(const zoo::Shape<double>& a, const zoo::Shape<double>& b,
                          const std::vector<V>& extra, std::mt19937& rng) {
  constexpr int kFib = 200;
  V best_u(1, 0, 0);
  double best = -std::numeric_limits<double>::infinity();
  auto consider = [&](const V& d) {
    const double n = d.norm();
    if (!(n > 0.0)) return;
    const V u = d / n;
    const double g = gap(a, b, u);
    if (g > best) { best = g; best_u = u; }
  };
  consider(center(b) - center(a));
  for (const V& d : extra) consider(d);
  const double ga = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kFib; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / kFib, r = std::sqrt(1.0 - y * y);
    consider(V(r * std::cos(ga * i), y, r * std::sin(ga * i)));
  }
  std::normal_distribution<double> nd(0.0, 1.0);
  double sigma = 0.2;
  for (int it = 0; it < 600 && sigma > 1e-11; ++it) {
    const double before = best;
    const double px = nd(rng);  // one statement each: argument order is unspecified
    const double py = nd(rng);
    const double pz = nd(rng);
    consider(best_u + sigma * V(px, py, pz));
    if (!(best > before)) sigma *= 0.93;
  }
  return best;
}

// Depth of x inside a shape: >= 0 certified inside with that clearance, < 0 not certified.
struct Facets {
  std::vector<V> n;
  std::vector<double> off;
  bool solid{false};
};

inline Facets facets(const dz::ConvexPolytope<double>& p, bool flat) {
  Facets f;
  if (flat) return f;
  double span = 0.0;
  for (std::size_t i = 0; i < p.n; ++i) span = std::max(span, (p.v[i] - p.v[0]).norm());
  for (std::size_t i = 0; i < p.n; ++i)
    for (std::size_t j = i + 1; j < p.n; ++j)
      for (std::size_t k = j + 1; k < p.n; ++k) {
        V nn = (p.v[j] - p.v[i]).cross(p.v[k] - p.v[i]);
        const double len = nn.norm();
        if (!(len > 1e-9 * span * span)) continue;
        nn /= len;
        const double o = nn.dot(p.v[i]);
        double lo = 0.0, hi = 0.0;
        for (std::size_t m = 0; m < p.n; ++m) {
          const double t = nn.dot(p.v[m]) - o;
          lo = std::min(lo, t);
          hi = std::max(hi, t);
        }
        const double tol = 1e-12 * span;
        if (hi <= tol && lo < -1e-6 * span) { f.n.push_back(nn); f.off.push_back(o); f.solid = true; }
        if (lo >= -tol && hi > 1e-6 * span) { f.n.push_back(-nn); f.off.push_back(-o); f.solid = true; }
      }
  return f;
}

inline double zone_depth(const dz::DangerZone<double>& z, const V& x) {
  return -golden_min([&](double s) {
    const V c = (1.0 - s) * z.o_a + s * z.o_b;
    return (x - c).norm() - ((1.0 - s) * z.R_a + s * z.R_b);
  });
}

inline double depth(const zoo::Shape<double>& x, const Facets& f, const V& q) {
  switch (x.kind) {
    case zoo::Kind::Sphere: return x.s.r - (q - x.s.c).norm();
    case zoo::Kind::Capsule: return x.c.r - seg_seg_dist(q, q, x.c.a, x.c.b);
    case zoo::Kind::Zone: return zone_depth(x.z, q);
    case zoo::Kind::Polytope: {
      if (!f.solid) return -1.0;
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < f.n.size(); ++i) d = std::min(d, f.off[i] - f.n[i].dot(q));
      return d;
    }
    default: return -1.0;  // point, triangle: only their own points (see interior_points)
  }
}

// Points of x by construction (convex combinations of its defining points).
inline void interior_points(const zoo::Shape<double>& x, std::mt19937& rng, std::vector<V>& out) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  switch (x.kind) {
    case zoo::Kind::Point: out.push_back(x.p.p); break;
    case zoo::Kind::Sphere: out.push_back(x.s.c); break;
    case zoo::Kind::Capsule:
      for (int i = 0; i <= 16; ++i) out.push_back(x.c.a + (i / 16.0) * (x.c.b - x.c.a));
      break;
    case zoo::Kind::Zone:
      for (int i = 0; i <= 16; ++i) out.push_back(x.z.o_a + (i / 16.0) * (x.z.o_b - x.z.o_a));
      break;
    case zoo::Kind::Triangle:
      for (int i = 0; i <= 12; ++i)
        for (int j = 0; i + j <= 12; ++j)
          out.push_back(x.t.v[0] + (i / 12.0) * (x.t.v[1] - x.t.v[0]) + (j / 12.0) * (x.t.v[2] - x.t.v[0]));
      break;
    case zoo::Kind::Polytope:
      for (std::size_t i = 0; i < x.poly.n; ++i) out.push_back(x.poly.v[i]);
      for (int k = 0; k < 48; ++k) {
        V q = V::Zero();
        double w = 0.0;
        for (std::size_t i = 0; i < x.poly.n; ++i) {
          const double wi = std::pow(u01(rng), 4.0);
          q += wi * x.poly.v[i];
          w += wi;
        }
        if (w > 0.0) out.push_back(q / w);
      }
      break;
  }
}

// Own points of x have depth >= 0 in x (0 when not computable).
inline double own_depth(const zoo::Shape<double>& x, const Facets& f, const V& q) {
  return std::max(0.0, depth(x, f, q));
}

struct Interval {
  double L, U;
};

inline Interval bounds(const zoo::Shape<double>& a, const zoo::Shape<double>& b,
                       const std::vector<V>& extra_dirs, std::mt19937& rng) {
  Interval iv{lower_bound(a, b, extra_dirs, rng), std::numeric_limits<double>::infinity()};
  const Facets fa = a.kind == zoo::Kind::Polytope ? facets(a.poly, a.flat) : Facets{};
  const Facets fb = b.kind == zoo::Kind::Polytope ? facets(b.poly, b.flat) : Facets{};
  std::vector<V> pa, pb;
  interior_points(a, rng, pa);
  interior_points(b, rng, pb);
  double best = -1.0;
  for (const V& q : pa) {
    const double db = depth(b, fb, q);
    if (db >= 0.0) best = std::max(best, own_depth(a, fa, q) + db);
  }
  for (const V& q : pb) {
    const double da = depth(a, fa, q);
    if (da >= 0.0) best = std::max(best, own_depth(b, fb, q) + da);
  }
  const V ca = center(a), cb = center(b);
  for (int i = 0; i <= 32; ++i) {
    const V q = ca + (i / 32.0) * (cb - ca);
    const double da = depth(a, fa, q), db = depth(b, fb, q);
    if (da >= 0.0 && db >= 0.0) best = std::max(best, da + db);
  }
  if (best >= 0.0) iv.U = -best;
  return iv;
}

}  // namespace ref
