// Random shape pairs for the GJK cross-check: every primitive and the analytic danger zone,
// with degenerate members (zero radius, zero-length capsule, coincident points, flat
// polytopes, zero-radius and one-ball-contains-the-other zones). Coordinates are rounded
// through float so that the float and double channels see the same geometry.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <utility>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"

namespace zoo {

using V = dz::Vec3<double>;
enum class Kind : std::uint8_t { Point, Sphere, Capsule, Triangle, Polytope, Zone };
inline const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Point: return "point";
    case Kind::Sphere: return "sphere";
    case Kind::Capsule: return "capsule";
    case Kind::Triangle: return "triangle";
    case Kind::Polytope: return "polytope";
    case Kind::Zone: return "zone";
  }
  return "?";
}

template <class S>
struct Shape {
  Kind kind{Kind::Point};
  dz::Point<S> p;
  dz::Sphere<S> s;
  dz::Capsule<S> c;
  dz::Triangle<S> t;
  dz::ConvexPolytope<S> poly;
  dz::DangerZone<S> z;
  bool flat{false};  // polytope known to be flat (no interior)
};

template <class S, class F>
decltype(auto) visit(const Shape<S>& x, F&& f) {
  switch (x.kind) {
    case Kind::Point: return f(x.p);
    case Kind::Sphere: return f(x.s);
    case Kind::Capsule: return f(x.c);
    case Kind::Triangle: return f(x.t);
    case Kind::Polytope: return f(x.poly);
    case Kind::Zone: break;
  }
  return f(x.z);
}

// Round through float. The volatile store keeps gcc 12.2's SLP vectoriser from dropping the
// double -> float -> double round trip of neighbouring values (docs/numerics.md).
inline double rf(double x) {
  volatile float f = static_cast<float>(x);
  return static_cast<double>(f);
}
inline V rf(const V& v) { return V(rf(v.x()), rf(v.y()), rf(v.z())); }

inline Shape<float> to_float(const Shape<double>& d) {
  Shape<float> f;
  f.kind = d.kind;
  f.flat = d.flat;
  f.p.p = d.p.p.cast<float>();
  f.s.c = d.s.c.cast<float>();
  f.s.r = static_cast<float>(d.s.r);
  f.c.a = d.c.a.cast<float>();
  f.c.b = d.c.b.cast<float>();
  f.c.r = static_cast<float>(d.c.r);
  for (int i = 0; i < 3; ++i) f.t.v[i] = d.t.v[i].cast<float>();
  f.poly.n = d.poly.n;
  for (std::size_t i = 0; i < d.poly.n; ++i) f.poly.v[i] = d.poly.v[i].cast<float>();
  f.z.o_a = d.z.o_a.cast<float>();
  f.z.o_b = d.z.o_b.cast<float>();
  f.z.R_a = static_cast<float>(d.z.R_a);
  f.z.R_b = static_cast<float>(d.z.R_b);
  return f;
}

class Generator {
 public:
  explicit Generator(std::uint32_t seed) : rng_(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int uint(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  V unit() {
    std::normal_distribution<double> n(0.0, 1.0);
    const double x = n(rng_);  // one statement each: argument order is unspecified
    const double y = n(rng_);
    const double z = n(rng_);
    const V d(x, y, z);
    return d.norm() > 1e-9 ? V(d.normalized()) : V(1, 0, 0);
  }
  V in_ball(double r) {
    const V u = unit();
    return u * r * std::cbrt(uni(0.0, 1.0));
  }
  bool coin(double p) { return uni(0.0, 1.0) < p; }

  // A shape of the given kind around c with size ~ scale; degenerate variants ~10 %.
  Shape<double> make(Kind k, const V& c, double scale) {
    Shape<double> x;
    x.kind = k;
    const bool degen = coin(0.1);
    switch (k) {
      case Kind::Point: x.p.p = rf(c); break;
      case Kind::Sphere:
        x.s.c = rf(c);
        x.s.r = degen ? 0.0 : rf(uni(0.2, 1.0) * scale);
        break;
      case Kind::Capsule: {
        V h = V::Zero();
        if (!degen) {
          const V u = unit();
          h = u * uni(0.2, 1.0) * scale;
        }
        x.c.a = rf(c - h);
        x.c.b = rf(c + h);
        x.c.r = (degen && coin(0.5)) ? 0.0 : rf(uni(0.05, 0.6) * scale);
        break;
      }
      case Kind::Triangle:
        for (int i = 0; i < 3; ++i) x.t.v[i] = rf(c + in_ball(scale));
        if (degen) x.t.v[2] = rf(0.3 * x.t.v[0] + 0.7 * x.t.v[1]);  // collinear
        break;
      case Kind::Polytope: {
        const int n = uint(4, 12);
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        x.flat = degen;
        const V e1 = unit(), e2 = unit().cross(e1).normalized();
        for (int i = 0; i < n; ++i) {
          V q = in_ball(scale);
          if (x.flat) q = (q.dot(e1)) * e1 + (q.dot(e2)) * e2;
          (void)x.poly.push(rf(c + m * q));
        }
        if (coin(0.1)) (void)x.poly.push(x.poly.v[0]);  // coincident vertices
        break;
      }
      case Kind::Zone: {
        const V u = unit();
        const V h = u * uni(0.0, 1.0) * scale;
        x.z.o_a = rf(c - h);
        x.z.o_b = rf(c + h);
        if (degen && coin(0.5)) {
          x.z.R_a = 0.0;
          x.z.R_b = 0.0;  // a segment
        } else if (degen) {
          x.z.R_a = rf(2.5 * scale);  // ball a contains ball b
          x.z.R_b = rf(0.1 * scale);
        } else {
          x.z.R_a = rf(uni(0.0, 0.6) * scale);
          x.z.R_b = rf(uni(0.0, 0.6) * scale);
        }
        break;
      }
    }
    return x;
  }

 private:
  std::mt19937 rng_;
};

}  // namespace zoo
