// Fixture of the delta-search benchmarks (bench_delta.cpp: times; bench_delta_count.cpp:
// callgrind instruction counts): the Comau Smart SiX against a humanoid of 15 capsules and the
// same humanoid tessellated into 360 triangles, 256 robot states that scale, and the
// configurations measured (Pipe).
#pragma once
#include <cmath>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "safety/kinematics/presets.hpp"
#include "safety/search/delta_search.hpp"
#if DZ_BENCH_LIBCCD
#include "sim/lib/libccd_check.hpp"
using PipelineCollider = dz::sim::LibccdSampledCollider<double>;
#else
// Without dz_sim the "pipeline" slot runs the own-GJK sampled hull through the custom hook.
struct PipelineCollider {
  explicit PipelineCollider(const dz::ObstacleSet<double>& s) : set(s) {}
  const dz::ObstacleSet<double>& set;
  std::unique_ptr<dz::SampledHull200<double>> hull = std::make_unique<dz::SampledHull200<double>>();
  bool collides(const dz::DangerZone<double>& z, std::size_t j) {
    return hull->build(z) != dz::Status::Ok ||
           dz::gjk_intersect<double>(*hull, dz::ObstacleView<double>{&set, j}).collides();
  }
};
#endif

namespace dz_bench {

using namespace dz;
template <class S>
using Chain = DhChain<S, kMaxJoints>;
template <class S>
using JV = JointVector<S, kMaxJoints>;

constexpr std::size_t kStates = 256;
constexpr double kMargin = 0.05;  // human-motion margin, m (1.6 m/s x (33 ms + 2 ms) ~ 0.056)

struct Bone {
  Vec3<double> a, b;
  double r;
};

// 15 capsules, standing at (g_human_x, 0.25, 0) facing the robot (-x), right hand reaching. m.
inline double g_human_x = 1.55;  // tuned so that most queries scale (frac_scaled counter)
inline void humanoid(Bone (&bones)[15]) {
  const Vec3<double> o(g_human_x, 0.25, 0.0);
  auto P = [&](double x, double y, double z) { return Vec3<double>(o + Vec3<double>(x, y, z)); };
  bones[0] = {P(0, 0, 1.62), P(0, 0, 1.70), 0.10};          // head
  bones[1] = {P(0, 0, 1.45), P(0, 0, 1.55), 0.05};          // neck
  bones[2] = {P(0, -0.10, 1.20), P(0, 0.10, 1.40), 0.14};   // chest
  bones[3] = {P(0, 0, 0.95), P(0, 0, 1.15), 0.14};          // abdomen
  bones[4] = {P(0, -0.10, 0.90), P(0, 0.10, 0.90), 0.12};   // pelvis
  bones[5] = {P(0, -0.22, 1.42), P(-0.10, -0.28, 1.15), 0.05};  // upper arm R
  bones[6] = {P(-0.10, -0.28, 1.15), P(-0.35, -0.25, 1.05), 0.045};  // forearm R (reaching)
  bones[7] = {P(-0.35, -0.25, 1.05), P(-0.45, -0.24, 1.03), 0.05};   // hand R
  bones[8] = {P(0, 0.22, 1.42), P(0, 0.28, 1.15), 0.05};    // upper arm L
  bones[9] = {P(0, 0.28, 1.15), P(0, 0.30, 0.90), 0.045};   // forearm L
  bones[10] = {P(0, 0.30, 0.90), P(0, 0.30, 0.80), 0.05};   // hand L
  bones[11] = {P(0, -0.10, 0.85), P(0, -0.11, 0.47), 0.075};  // thigh R
  bones[12] = {P(0, -0.11, 0.47), P(0, -0.11, 0.08), 0.06};   // shin R
  bones[13] = {P(0, 0.10, 0.85), P(0, 0.11, 0.47), 0.075};    // thigh L
  bones[14] = {P(0, 0.11, 0.47), P(0, 0.11, 0.08), 0.06};     // shin L
}

// Capsule -> closed triangle mesh that contains it: 6 sectors, circumscribed rings at both ends
// and poles pushed out: 6 (cap a) + 12 (mantle) + 6 (cap b) = 24 triangles per capsule.
template <class S>
void add_tessellated(ObstacleSet<S>& set, const Bone& bn, int index) {
  constexpr int kSec = 6;
  const Vec3<double> ax = (bn.b - bn.a).normalized();
  Vec3<double> u = ax.unitOrthogonal(), w = ax.cross(u);
  const double rr = bn.r / std::cos(3.14159265358979 / kSec) / std::cos(3.14159265358979 / 4);
  Vec3<double> ra[kSec], rb[kSec];
  for (int k = 0; k < kSec; ++k) {
    const double t = 2 * 3.14159265358979 * k / kSec;
    const Vec3<double> d = std::cos(t) * u + std::sin(t) * w;
    ra[k] = bn.a + rr * d;
    rb[k] = bn.b + rr * d;
  }
  const Vec3<double> pa = bn.a - 1.5 * bn.r * ax, pb = bn.b + 1.5 * bn.r * ax;
  auto cv = [](const Vec3<double>& v) { return Vec3<S>(v.cast<S>()); };
  for (int k = 0; k < kSec; ++k) {
    const int n = (k + 1) % kSec;
    set.add_triangle(cv(pa), cv(ra[k]), cv(ra[n]), S(kMargin), index);
    set.add_triangle(cv(ra[k]), cv(rb[k]), cv(rb[n]), S(kMargin), index);
    set.add_triangle(cv(ra[k]), cv(rb[n]), cv(ra[n]), S(kMargin), index);
    set.add_triangle(cv(pb), cv(rb[n]), cv(rb[k]), S(kMargin), index);
  }
}

template <class S>
struct Fixture {
  Chain<S> chain;
  std::unique_ptr<ObstacleSet<S>> capsules = std::make_unique<ObstacleSet<S>>(gjk_touch_tolerance<S>());
  std::unique_ptr<ObstacleSet<S>> triangles = std::make_unique<ObstacleSet<S>>(gjk_touch_tolerance<S>());
  std::vector<JV<S>> q, qd;
  SearchConfig<S> cfg;
  Fixture() {
    make_preset(Preset::ComauSmartSix, chain);
    Bone bones[15];
    humanoid(bones);
    for (int i = 0; i < 15; ++i) {
      capsules->add_capsule(bones[i].a.cast<S>(), bones[i].b.cast<S>(), S(bones[i].r), S(kMargin), i);
      add_tessellated(*triangles, bones[i], i);
    }
    cfg.method = ZoneMethod::Analytic;
    cfg.tolerance = S(1e-3);
    cfg.braking.mode = BrakingPolicy<S>::Constant;
    cfg.braking.Tb = S(0.2823);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    const double q0[6] = {0.25, 0.35, -0.6, 0.0, 0.5, 0.0};
    const double kSign[6] = {-1, 1, 1, 1, 1, 1};
    for (std::size_t k = 0; k < kStates; ++k) {
      JV<S> a = JV<S>::Zero(), v = JV<S>::Zero();
      for (int j = 0; j < 6; ++j) {  // a neighbourhood of one pose, moving towards the human
        a[j] = S(q0[j] + 0.12 * u(rng));
        v[j] = S((0.45 + 0.25 * u(rng)) * double(chain.qd_max[j]) * (j < 3 ? 1.0 : 0.3) * kSign[j]);
      }
      q.push_back(a);
      qd.push_back(v);
    }
  }
};

template <class S>
Fixture<S>& fixture() {
  static Fixture<S> f;
  return f;
}

// Analytic: the library default (closed-form narrow phase for the swept shapes since issue 12).
// AnalyticGjk: the same with the own GJK as narrow phase (the default before issue 12).
// AnalyticCold: AnalyticGjk before the warm start (warm_start = false, separation_precision = 0).
// AnalyticCf / AnalyticCfShared: closed form (= default) and closed form + shared upper bound.
enum class Pipe { Analytic, AnalyticGjk, AnalyticCold, AnalyticNoSep, AnalyticShared, AnalyticCf, AnalyticCfShared, Sampled, Exact, Libccd };

template <class S>
DeltaResult<S> run(Fixture<S>& f, Pipe p, const ObstacleSet<S>& set, std::size_t k,
                   PipelineCollider* ccd) {
  (void)ccd;
  SearchConfig<S> c = f.cfg;
  if (p == Pipe::AnalyticShared || p == Pipe::AnalyticCfShared) c.exact_per_link = false;
  if (p == Pipe::AnalyticNoSep) c.compute_separation = false;
  if (p == Pipe::AnalyticGjk || p == Pipe::AnalyticCold) c.narrow = NarrowPhase::Gjk;
  if (p == Pipe::AnalyticCold) {
    c.warm_start = false;
    c.separation_precision = S(0);
  }
  if (p == Pipe::AnalyticCf || p == Pipe::AnalyticCfShared) c.narrow = NarrowPhase::ClosedForm;
  if (p == Pipe::Sampled) c.method = ZoneMethod::Sampled;
  if (p == Pipe::Exact) c.method = ZoneMethod::Exact;
  if constexpr (std::is_same_v<S, double>) {
    if (p == Pipe::Libccd) return delta_search_with(f.chain, f.q[k], f.qd[k], set, c, *ccd);
  }
  return delta_search(f.chain, f.q[k], f.qd[k], set, c);
}

}  // namespace dz_bench
