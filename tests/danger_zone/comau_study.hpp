// Table III study (paper Section V): per Comau link, mean relative volume error of the convex
// representations against the exact zone, over random states (q within limits, |qd| <= qd_max,
// Tb = 0.2823 s). The per-state computation is sim/studies/table3_core.hpp (shared with
// `dz sim table3`); this aggregator keeps the test's generator (mt19937_64, seed 2823).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dz_volume.hpp"
#include "sim/studies/table3_core.hpp"
#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"

namespace dzt {

using dz::sim::kComauLinks;
using dz::sim::kPaperTable3;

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
    dz::JointVector<double, dz::kMaxJoints> q, qd;
    dz::sim::random_joint_state(chain, [&] { return u01(g); }, q, qd);
    dz::sim::LinkVolumes v[kComauLinks];
    t.status_errors += dz::sim::table3_state(chain, q, qd, Tb, meshes, hull, mesh, v);
    for (int i = 0; i < kComauLinks; ++i) {
      if (!v[i].used) continue;
      const double ve = v[i].ve, va = v[i].va;
      const double ra = (va - ve) / ve;
      t.n_used[i]++;
      rel[i].push_back(ra);
      t.sigma_a[i] += ra;
      t.max_a[i] = std::fmax(t.max_a[i], ra);
      t.min_a[i] = std::fmin(t.min_a[i], ra);
      if (meshes) {
        const double vb = v[i].vb, vc = v[i].vc;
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
