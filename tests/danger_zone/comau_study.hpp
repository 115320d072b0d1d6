// Table III study (paper Section V): per Comau link, mean relative volume error of the convex
// representations against the exact zone, over random states (q within limits, |qd| <= qd_max,
// Tb = 0.2823 s). Shared by the test (test_table3.cpp) and the tool (table3_study.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dz_volume.hpp"
#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"

namespace dzt {

constexpr int kComauLinks = 6;
constexpr double kPaperTable3[kComauLinks] = {0.0, 3.9, 0.9, 6.5, 0.0, 0.7};  // percent

struct Table3 {
  long n_states{0};
  long n_used[kComauLinks]{};      // states with a non-empty exact zone
  double sigma_a[kComauLinks]{};   // mean (V_a - V_exact) / V_exact, analytic round cone
  double sigma_b[kComauLinks]{};   // same for the circumscribed SampledHull200 (mesh volume)
  double sigma_c[kComauLinks]{};   // same for the conservative exact mesh (c)
  double median_a[kComauLinks]{};
  double se_a[kComauLinks]{};      // standard error of sigma_a: sample std / sqrt(n_used)
  double frac_over_10pct[kComauLinks]{};  // share of states with (a) error > 10 %
  double max_a[kComauLinks]{};
  double min_a[kComauLinks]{};
  double min_b_minus_a{0};         // min over all of V_b - V_a (must be >= 0)
  double min_c_minus_exact{0};     // min over all of V_c - V_exact (must be >= 0, relative)
  int status_errors{0};
};

inline Table3 comau_table3(long n_states, std::uint64_t seed, bool meshes) {
  Table3 t;
  t.n_states = n_states;
  for (int i = 0; i < kComauLinks; ++i) { t.min_a[i] = 1e9; }
  t.min_b_minus_a = 1e9;
  t.min_c_minus_exact = 1e9;
  dz::DhChain<double, dz::kMaxJoints> chain;
  if (dz::make_preset(dz::Preset::ComauSmartSix, chain) != dz::Status::Ok) {
    t.status_errors++;
    return t;
  }
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double Tb = 0.2823;
  dz::SampledHull200<double> hull;
  dz::ExactMeshDefault<double> mesh;
  std::vector<double> rel[kComauLinks];
  for (long it = 0; it < n_states; ++it) {
    dz::JointVector<double, dz::kMaxJoints> q = dz::JointVector<double, dz::kMaxJoints>::Zero();
    dz::JointVector<double, dz::kMaxJoints> qd = q;
    for (std::size_t j = 0; j < chain.n_joints; ++j) {
      const Eigen::Index k = static_cast<Eigen::Index>(j);
      q[k] = chain.q_min[j] + (chain.q_max[j] - chain.q_min[j]) * u01(g);
      qd[k] = chain.qd_max[j] * (2.0 * u01(g) - 1.0);
    }
    dz::WireModel<double, dz::kMaxJoints> w;
    dz::LinkState<double> links[dz::kMaxJoints + 1];
    std::size_t nl = 0;
    if (dz::wire_model(chain, q, qd, w) != dz::Status::Ok ||
        dz::link_states(w, links, nl) != dz::Status::Ok || nl != kComauLinks) {
      t.status_errors++;
      continue;
    }
    for (int i = 0; i < kComauLinks; ++i) {
      dz::DangerZone<double> z;
      dz::ExactDz<double> e;
      if (dz::make_danger_zone(links[i], Tb, 1.0, z) != dz::Status::Ok ||
          dz::make_exact_dz(links[i], Tb, 1.0, e) != dz::Status::Ok) {
        t.status_errors++;
        continue;
      }
      const double ve = exact_dz_volume(e);
      if (!(ve > 1e-12)) continue;  // below 1 mm^3 the ratio is rounding noise
      const double va = round_cone_volume(z);
      const double ra = (va - ve) / ve;
      t.n_used[i]++;
      rel[i].push_back(ra);
      t.sigma_a[i] += ra;
      t.max_a[i] = std::fmax(t.max_a[i], ra);
      t.min_a[i] = std::fmin(t.min_a[i], ra);
      if (meshes) {
        if (hull.build(z) != dz::Status::Ok || mesh.build(z, links[i], Tb, 1.0) != dz::Status::Ok) {
          t.status_errors++;
          continue;
        }
        const double vb = mesh_volume(hull), vc = mesh_volume(mesh);
        t.sigma_b[i] += (vb - ve) / ve;
        t.sigma_c[i] += (vc - ve) / ve;
        t.min_b_minus_a = std::fmin(t.min_b_minus_a, (vb - va) / ve);
        t.min_c_minus_exact = std::fmin(t.min_c_minus_exact, (vc - ve) / ve);
      }
    }
  }
  for (int i = 0; i < kComauLinks; ++i) {
    const double n = t.n_used[i] > 0 ? static_cast<double>(t.n_used[i]) : 1.0;
    t.sigma_a[i] /= n;
    t.sigma_b[i] /= n;
    t.sigma_c[i] /= n;
    if (rel[i].size() > 1) {
      double ss = 0;
      for (double r : rel[i]) ss += (r - t.sigma_a[i]) * (r - t.sigma_a[i]);
      t.se_a[i] = std::sqrt(ss / static_cast<double>(rel[i].size() - 1)) / std::sqrt(n);
    }
    if (!rel[i].empty()) {
      std::sort(rel[i].begin(), rel[i].end());
      t.median_a[i] = rel[i][rel[i].size() / 2];
      t.frac_over_10pct[i] =
          static_cast<double>(rel[i].end() - std::upper_bound(rel[i].begin(), rel[i].end(), 0.1)) /
          static_cast<double>(rel[i].size());
    }
  }
  return t;
}

inline void print_table3(const Table3& t, bool meshes) {
  std::printf("Table III (Comau Smart SiX, %ld random states, Tb = 0.2823 s): mean relative volume "
              "error vs the exact zone [%%]\n", t.n_states);
  std::printf("link | paper | (a) mean  median  >10%% share [min .. max]  ");
  if (meshes) std::printf("| (b) SampledHull200 | (c) ExactMesh");
  std::printf("\n");
  for (int i = 0; i < kComauLinks; ++i) {
    std::printf("  %d  | %4.1f  | %7.3f %7.3f  %6.2f%%  [%6.3f .. %7.3f] ", i + 1, kPaperTable3[i],
                100 * t.sigma_a[i], 100 * t.median_a[i], 100 * t.frac_over_10pct[i],
                100 * t.min_a[i], 100 * t.max_a[i]);
    if (meshes) std::printf("| %9.3f          | %8.3f", 100 * t.sigma_b[i], 100 * t.sigma_c[i]);
    std::printf("\n");
  }
}

}  // namespace dzt
