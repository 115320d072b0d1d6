#include "sim/baselines/triangle_baselines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/referee/segment_distance.hpp"

namespace dz::sim {
namespace {

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
V3 closest_on_triangle(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const V3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const V3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double den = 1.0 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

// Whether the segment [p, q] crosses the triangle (Moller-Trumbore on the segment).
bool segment_hits_triangle(const V3& p, const V3& q, const Triangle& t) {
  const V3 dir = q - p, e1 = t.v[1] - t.v[0], e2 = t.v[2] - t.v[0];
  const V3 h = dir.cross(e2);
  const double det = e1.dot(h);
  if (std::fabs(det) < 1e-300) return false;  // parallel: the edge distances decide
  const V3 s = p - t.v[0];
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const V3 qv = s.cross(e1);
  const double v = dir.dot(qv) / det;
  if (v < 0 || u + v > 1) return false;
  const double w = e2.dot(qv) / det;
  return w >= 0 && w <= 1;
}

}  // namespace

double segment_triangle_distance(const V3& a, const V3& b, const Triangle& t) {
  if (segment_hits_triangle(a, b, t)) return 0.0;
  double d = std::min((a - closest_on_triangle(a, t.v[0], t.v[1], t.v[2])).norm(),
                      (b - closest_on_triangle(b, t.v[0], t.v[1], t.v[2])).norm());
  for (int k = 0; k < 3; ++k)  // bound: 3 edges
    d = std::min(d, segment_distance(a, b, t.v[k], t.v[(k + 1) % 3]));
  return d;
}

BaselineResult method_delta_triangles(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                                      const std::vector<Triangle>& tris, const BaselineParams& prm) {
  BaselineResult out;
  if (m != Method::Z && m != Method::C) return out;  // InvalidArgument
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  out.status = links_of(chain, q, qd_n, links, nl);
  if (out.status != Status::Ok) return out;
  out.delta = 1.0;
  for (std::size_t i = 0; i < nl; ++i) {  // bound: kMaxJoints + 1
    const LinkState<double>& l = links[i];
    if (!link_moves(l, 0.0)) continue;
    double di = 1.0, d_sep = std::numeric_limits<double>::infinity();
    for (const Triangle& t : tris) {
      const double d = segment_triangle_distance(l.r_a, l.r_b, t);
      d_sep = std::min(d_sep, d);
      if (m != Method::Z) continue;
      double qmax = -std::numeric_limits<double>::infinity();
      for (const V3& v : t.v) qmax = std::max({qmax, (v - l.r_a).dot(l.v_a), (v - l.r_b).dot(l.v_b)});
      if (!(qmax > 0)) continue;
      di = std::min(di, d > 0 ? std::clamp(d * d / (prm.Tb * qmax), 0.0, 1.0) : 0.0);
    }
    if (m == Method::C) di = costanzo_delta_at(l, d_sep, prm);
    if (di < out.delta) {
      out.delta = di;
      out.limiting_link = int(i);
    }
  }
  return out;
}

}  // namespace dz::sim
