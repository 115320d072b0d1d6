// Robot presets, reproducing the manufacturers' tables copied in docs/kinematics.md exactly.
// Tables are double constants narrowed to S at compile time; angles in rad, lengths in m.
#pragma once
#include "safety/kinematics/dh_chain.hpp"

namespace dz {

enum class Preset : std::uint8_t { ComauSmartSix, Ur5e, Ur10e, FrankaPanda, KukaIiwa14 };

inline constexpr std::size_t kPresetCount = 5;
// Longest accepted preset name (bounds the name comparison loop). WCET: O(this) per compare.
inline constexpr std::size_t kMaxPresetNameLength = 32;

// The paper's braking time of the Comau Smart SiX (Section V, item 5), s.
inline constexpr double kComauPaperBrakingTime = 0.2823;
template <class S>
constexpr S comau_paper_braking_time() {
  return S(kComauPaperBrakingTime);
}

namespace preset_detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;
// UR e-series and KUKA iiwa publish no joint acceleration bound (docs/kinematics.md). We assume a
// conservative full-speed stop over kAssumedStopTime seconds: qdd_max = qd_max / 1.0 s. A lower
// qdd_max gives a longer adaptive braking time (eq. 14) and therefore larger danger zones, so
// under-estimating the deceleration capability is the safe direction. (Comau: 0.28 s in the paper.)
inline constexpr double kAssumedStopTime = 1.0;

// One robot's table in S. The tables below are written in double; TableOf<float> is narrowed
// from them by the compiler (narrow, constexpr).
template <class S>
struct TableOf {
  DhConvention conv;
  std::size_t n;
  S d[kMaxJoints], a[kMaxJoints], alpha[kMaxJoints], theta[kMaxJoints];
  bool has_flange;
  S flange_d;
  S q_min[kMaxJoints], q_max[kMaxJoints], qd_max[kMaxJoints], qdd_max[kMaxJoints];
};
using Table = TableOf<double>;

inline constexpr double kT = kAssumedStopTime;
inline constexpr double kUr5eQd = 3.1416;
inline constexpr double kUrRange = 2.0 * kPi;

// Comau Smart SiX 6-1.4, standard DH, theta offset -pi/2 on joint 2 (docs/kinematics.md).
inline constexpr Table kComau{
    DhConvention::Standard, 6,
    {0.450, 0.0, 0.0, 0.64707, 0.0, 0.095, 0.0},
    {0.150, 0.590, 0.130, 0.0, 0.0, 0.0, 0.0},
    {-kPi / 2, 0.0, -kPi / 2, kPi / 2, -kPi / 2, 0.0, 0.0},
    {0.0, -kPi / 2, 0.0, 0.0, 0.0, 0.0, 0.0},
    false, 0.0,
    {-170 * kDeg, -85 * kDeg, -90 * kDeg, -210 * kDeg, -130 * kDeg, -2700 * kDeg, 0.0},
    {170 * kDeg, 155 * kDeg, 80 * kDeg, 210 * kDeg, 130 * kDeg, 2700 * kDeg, 0.0},
    {2.443, 2.793, 2.967, 7.854, 6.545, 9.599, 0.0},
    {6.5, 8.5, 10.0, 15.0, 20.0, 20.0, 0.0}};  // the paper's conservative bounds (Section V)

// UR5e, standard DH (UR's published kinematics), 3.1416 rad/s on every joint, range +-2 pi.
inline constexpr Table kUr5e{
    DhConvention::Standard, 6,
    {0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996, 0.0},
    {0.0, -0.425, -0.3922, 0.0, 0.0, 0.0, 0.0},
    {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0, 0.0},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    false, 0.0,
    {-kUrRange, -kUrRange, -kUrRange, -kUrRange, -kUrRange, -kUrRange, 0.0},
    {kUrRange, kUrRange, kUrRange, kUrRange, kUrRange, kUrRange, 0.0},
    {kUr5eQd, kUr5eQd, kUr5eQd, kUr5eQd, kUr5eQd, kUr5eQd, 0.0},
    {kUr5eQd / kT, kUr5eQd / kT, kUr5eQd / kT, kUr5eQd / kT, kUr5eQd / kT, kUr5eQd / kT, 0.0}};

// UR10e, standard DH.
inline constexpr Table kUr10e{
    DhConvention::Standard, 6,
    {0.1807, 0.0, 0.0, 0.17415, 0.11985, 0.11655, 0.0},
    {0.0, -0.6127, -0.57155, 0.0, 0.0, 0.0, 0.0},
    {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0, 0.0},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    false, 0.0,
    {-kUrRange, -kUrRange, -kUrRange, -kUrRange, -kUrRange, -kUrRange, 0.0},
    {kUrRange, kUrRange, kUrRange, kUrRange, kUrRange, kUrRange, 0.0},
    {2.0944, 2.0944, 3.1416, 3.1416, 3.1416, 3.1416, 0.0},
    {2.0944 / kT, 2.0944 / kT, 3.1416 / kT, 3.1416 / kT, 3.1416 / kT, 3.1416 / kT, 0.0}};

// Franka Emika Panda, MODIFIED DH: a[] = a(i-1), alpha[] = alpha(i-1); flange row d = 0.107.
inline constexpr Table kPanda{
    DhConvention::Modified, 7,
    {0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0},
    {0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088},
    {0.0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    true, 0.107,
    {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973},
    {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973},
    {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61},
    {15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0}};

// KUKA LBR iiwa 14 R820, standard DH, 7 joints; row 7's d = 0.126 is the flange distance.
inline constexpr Table kIiwa{
    DhConvention::Standard, 7,
    {0.36, 0.0, 0.42, 0.0, 0.40, 0.0, 0.126},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {-kPi / 2, kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, kPi / 2, 0.0},
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    false, 0.0,
    {-170 * kDeg, -120 * kDeg, -170 * kDeg, -120 * kDeg, -170 * kDeg, -120 * kDeg, -175 * kDeg},
    {170 * kDeg, 120 * kDeg, 170 * kDeg, 120 * kDeg, 170 * kDeg, 120 * kDeg, 175 * kDeg},
    {1.4834, 1.4834, 1.7452, 1.3089, 2.2688, 2.356, 2.356},
    {1.4834 / kT, 1.4834 / kT, 1.7452 / kT, 1.3089 / kT, 2.2688 / kT, 2.356 / kT, 2.356 / kT}};

// The tables in S, narrowed by the compiler (constexpr): a float target stores float constants
// and converts nothing from double at run time (the M4F has no double unit).
template <class S>
constexpr TableOf<S> narrow(const Table& t) {
  TableOf<S> o{t.conv, t.n, {}, {}, {}, {}, t.has_flange, S(t.flange_d), {}, {}, {}, {}};
  for (std::size_t i = 0; i < kMaxJoints; ++i) {  // bound: kMaxJoints
    o.d[i] = S(t.d[i]);
    o.a[i] = S(t.a[i]);
    o.alpha[i] = S(t.alpha[i]);
    o.theta[i] = S(t.theta[i]);
    o.q_min[i] = S(t.q_min[i]);
    o.q_max[i] = S(t.q_max[i]);
    o.qd_max[i] = S(t.qd_max[i]);
    o.qdd_max[i] = S(t.qdd_max[i]);
  }
  return o;
}

template <class S>
struct Tables {
  static constexpr TableOf<S> comau = narrow<S>(kComau);
  static constexpr TableOf<S> ur5e = narrow<S>(kUr5e);
  static constexpr TableOf<S> ur10e = narrow<S>(kUr10e);
  static constexpr TableOf<S> panda = narrow<S>(kPanda);
  static constexpr TableOf<S> iiwa = narrow<S>(kIiwa);
};

template <class S>
inline const TableOf<S>* table_of(Preset p) {
  switch (p) {
    case Preset::ComauSmartSix: return &Tables<S>::comau;
    case Preset::Ur5e: return &Tables<S>::ur5e;
    case Preset::Ur10e: return &Tables<S>::ur10e;
    case Preset::FrankaPanda: return &Tables<S>::panda;
    case Preset::KukaIiwa14: return &Tables<S>::iiwa;
  }
  return nullptr;
}

// Bounded C-string equality; strings longer than kMaxPresetNameLength never match.
inline bool name_equals(const char* a, const char* b) {
  for (std::size_t i = 0; i <= kMaxPresetNameLength; ++i) {  // bound: kMaxPresetNameLength
    if (a[i] != b[i]) return false;
    if (a[i] == '\0') return true;
  }
  return false;
}

}  // namespace preset_detail

// "comau_smartsix", "ur5e", "ur10e", "franka_panda", "kuka_iiwa14"; "unknown" otherwise.
inline const char* preset_name(Preset p) {
  switch (p) {
    case Preset::ComauSmartSix: return "comau_smartsix";
    case Preset::Ur5e: return "ur5e";
    case Preset::Ur10e: return "ur10e";
    case Preset::FrankaPanda: return "franka_panda";
    case Preset::KukaIiwa14: return "kuka_iiwa14";
  }
  return "unknown";
}

// False (out untouched) for an unknown or null name.
inline bool preset_from_name(const char* name, Preset& out) {
  if (name == nullptr) return false;
  constexpr Preset kAll[kPresetCount] = {Preset::ComauSmartSix, Preset::Ur5e, Preset::Ur10e,
                                         Preset::FrankaPanda, Preset::KukaIiwa14};
  for (std::size_t i = 0; i < kPresetCount; ++i) {  // bound: kPresetCount
    if (preset_detail::name_equals(name, preset_name(kAll[i]))) {
      out = kAll[i];
      return true;
    }
  }
  return false;
}

// Fills `out` with the preset (clearance 0 on every link). InvalidArgument for an unknown value.
template <class S>
Status make_preset(Preset p, DhChain<S, kMaxJoints>& out) {
  const preset_detail::TableOf<S>* t = preset_detail::table_of<S>(p);
  if (t == nullptr) return Status::InvalidArgument;
  DhChain<S, kMaxJoints> c;
  c.convention = t->conv;
  c.n_joints = t->n;
  for (std::size_t i = 0; i < kMaxJoints; ++i) {  // bound: kMaxJoints
    c.row[i].d = t->d[i];
    c.row[i].a = t->a[i];
    c.row[i].alpha = t->alpha[i];
    c.row[i].theta_offset = t->theta[i];
    c.q_min[i] = t->q_min[i];
    c.q_max[i] = t->q_max[i];
    c.qd_max[i] = t->qd_max[i];
    c.qdd_max[i] = t->qdd_max[i];
  }
  c.has_flange = t->has_flange;
  c.flange = DhRow<S>{};
  c.flange.d = t->flange_d;
  for (std::size_t i = 0; i < kMaxJoints + 1; ++i) c.clearance[i] = S(0);  // bound: kMaxJoints + 1
  const Status st = c.validate();
  if (st != Status::Ok) return st;
  out = c;
  return Status::Ok;
}

}  // namespace dz
