// libccd 2.1 adapter: C callbacks over the type-erased CcdShape, with call counting and the
// fail-safe mitigation of libccd's "cap reached = no intersection" answer.
#include "sim/lib/ccd_adapter.hpp"

#include <ccd/ccd.h>

#include <cmath>

namespace dz {
namespace sim {
namespace {

void support_cb(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const CcdShape* s = static_cast<const CcdShape*>(obj);
  s->calls += 1;
  double d[3] = {dir->v[0], dir->v[1], dir->v[2]};
  double p[3] = {0.0, 0.0, 0.0};
  s->support(s->obj, d, p);
  out->v[0] = p[0];
  out->v[1] = p[1];
  out->v[2] = p[2];
}

void center_cb(const void* obj, ccd_vec3_t* out) {
  const CcdShape* s = static_cast<const CcdShape*>(obj);
  double p[3] = {0.0, 0.0, 0.0};
  s->center(s->obj, p);
  out->v[0] = p[0];
  out->v[1] = p[1];
  out->v[2] = p[2];
}

ccd_t make_ccd() {
  ccd_t c;
  CCD_INIT(&c);
  c.support1 = support_cb;
  c.support2 = support_cb;
  c.center1 = center_cb;
  c.center2 = center_cb;
  c.max_iterations = kCcdMaxIterations;
  c.mpr_tolerance = kCcdMprTolerance;
  return c;
}

// NaN anywhere makes libccd's comparisons false, which mostly reads "no intersection":
// probe the centres and one support point first and answer collision.
bool finite_inputs(const CcdShape& a, const CcdShape& b) {
  double p[3], q[3];
  const double d[3] = {1.0, 0.0, 0.0};
  a.center(a.obj, p);
  b.center(b.obj, q);
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p[i]) || !std::isfinite(q[i])) return false;
  a.support(a.obj, d, p);
  b.support(b.obj, d, q);
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p[i]) || !std::isfinite(q[i])) return false;
  return true;
}

}  // namespace

CcdResult ccd_gjk(const CcdShape& a, const CcdShape& b, unsigned long max_iterations) {
  CcdResult r;
  if (!finite_inputs(a, b)) return r;  // collides = true
  ccd_t c = make_ccd();
  c.max_iterations = max_iterations;
  a.calls = 0;
  b.calls = 0;
  r.raw = ccdGJKIntersect(&a, &b, &c);
  r.support_calls = a.calls + b.calls;
  r.iterations = a.calls > 0 ? a.calls - 1 : 0;  // one support before the loop
  r.cap_reached = r.iterations >= max_iterations;  // also flags a legitimate exit on the last one
  r.collides = (r.raw == 1) || r.cap_reached;
  return r;
}

CcdResult ccd_mpr(const CcdShape& a, const CcdShape& b) {
  CcdResult r;
  if (!finite_inputs(a, b)) return r;
  const ccd_t c = make_ccd();
  a.calls = 0;
  b.calls = 0;
  r.raw = ccdMPRIntersect(&a, &b, &c);
  r.support_calls = a.calls + b.calls;
  r.iterations = a.calls;
  r.cap_reached = r.iterations > kCcdMaxIterations;
  r.collides = (r.raw == 1) || r.cap_reached;
  return r;
}

}  // namespace sim
}  // namespace dz
