#include "sim/lib/zone_build.hpp"

#include <memory>
#include <stdexcept>

#include "safety/core/capacities.hpp"
#include "safety/kinematics/wire_model.hpp"

#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"

namespace dz::sim {

namespace {

[[noreturn]] void fail(const std::string& what, Status st) {
  throw std::runtime_error(what + " failed: " + to_string(st));
}

template <class M>
Mesh to_mesh(const M& m, const std::string& name) {
  Mesh out;
  out.name = name;
  out.vertices.reserve(M::kVertices);
  for (std::size_t i = 0; i < M::kVertices; ++i)
    out.vertices.push_back({m.vertex[i].x(), m.vertex[i].y(), m.vertex[i].z()});
  const auto& tri = M::triangles();
  out.triangles.reserve(M::kTriangles);
  for (std::size_t i = 0; i < M::kTriangles; ++i) out.triangles.push_back({tri[i][0], tri[i][1], tri[i][2]});
  return out;
}

// Drawing resolution of the analytic round cone (the hull is circumscribed, so the drawing
// contains the analytic zone; it is only a visual).
using AnalyticDrawing = SampledHull<double, kAnalyticDrawRings, kAnalyticDrawSectors>;

}  // namespace

bool zone_repr_from_name(const std::string& s, ZoneRepr& out) {
  if (s == "analytic") { out = ZoneRepr::Analytic; return true; }
  if (s == "sampled") { out = ZoneRepr::Sampled; return true; }
  if (s == "exact") { out = ZoneRepr::Exact; return true; }
  return false;
}

const char* zone_repr_name(ZoneRepr r) {
  switch (r) {
    case ZoneRepr::Analytic: return "analytic";
    case ZoneRepr::Sampled: return "sampled";
    case ZoneRepr::Exact: return "exact";
  }
  return "unknown";
}

std::vector<LinkZone> build_zones(const StateSpec& s, ZoneRepr repr) {
  const JointVector<double, kMaxJoints> q = to_joint_vector<double>(s.q);
  const JointVector<double, kMaxJoints> qd = to_joint_vector<double>(s.qd);
  Status st = check_joint_limits(s.robot.chain, q, qd);
  if (st != Status::Ok) fail("check_joint_limits", st);
  // The same input domain as `dz check` (docs/safety-domain.md): T_b <= kMaxBrakingTime, frame
  // origins and speeds within kMaxCoordinate / kMaxLinkSpeed; beyond it, out_of_range (exit 1).
  if (!(s.Tb <= kMaxBrakingTime))
    throw std::runtime_error("Tb = " + Json(s.Tb).dump() + " s is outside the core's domain (<= " +
                             Json(kMaxBrakingTime).dump() + " s): " + to_string(Status::OutOfRange));
  WireModel<double, kMaxJoints> wire;
  st = wire_model(s.robot.chain, q, qd, wire);
  if (st != Status::Ok) fail("wire_model", st);
  st = wire_in_domain(wire);
  if (st != Status::Ok) fail("wire_in_domain", st);
  LinkState<double> links[kMaxJoints + 1];
  std::size_t n_links = 0;
  st = link_states(wire, links, n_links);
  if (st != Status::Ok) fail("link_states", st);

  std::vector<LinkZone> out;
  for (std::size_t i = 0; i < n_links; ++i) {
    LinkZone z;
    z.link = i;
    z.state = links[i];
    st = make_danger_zone(links[i], s.Tb, 1.0, z.zone);
    const std::string what = "link " + std::to_string(i) + ": ";
    if (st != Status::Ok) fail(what + "make_danger_zone", st);
    const std::string name = "link_" + std::to_string(i) + " " + zone_repr_name(repr);
    switch (repr) {
      case ZoneRepr::Analytic: {
        auto h = std::make_unique<AnalyticDrawing>();
        st = h->build(z.zone);
        if (st != Status::Ok) fail(what + "SampledHull::build (analytic drawing)", st);
        z.mesh = to_mesh(*h, name);
        break;
      }
      case ZoneRepr::Sampled: {
        auto h = std::make_unique<SampledHull200<double>>();
        st = h->build(z.zone);
        if (st != Status::Ok) fail(what + "SampledHull200::build", st);
        z.mesh = to_mesh(*h, name);
        break;
      }
      case ZoneRepr::Exact: {
        auto m = std::make_unique<ExactMeshDefault<double>>();
        st = m->build(z.zone, links[i], s.Tb, 1.0);
        if (st != Status::Ok) fail(what + "ExactMesh::build", st);
        z.mesh = to_mesh(*m, name);
        z.outward_bound = m->outward_bound();
        break;
      }
    }
    out.push_back(std::move(z));
  }
  return out;
}

}  // namespace dz::sim
