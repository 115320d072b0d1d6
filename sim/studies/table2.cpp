// `dz sim table2`: one collision query, danger zone vs a convex obstacle of ~100 vertices
// (paper Table II). Run k: a random state of the Comau (Table III distribution), a random moving
// link with a non-trivial zone, and a random convex obstacle (an ellipsoid polytope of 98 vertices,
// random axes 5-30 cm and orientation) placed along a random direction so that about half of the
// pairs collide. Per run every method answers the same query `reps` times; the time per query is
// the mean over the repetitions. Methods:
//   analytic_gjk   our analytic round cone (exact O(1) support) + our bounded GJK (the product)
//   hull435_gjk    our circumscribed sampled hull, 434 vertices + our GJK
//   ccd_gjk        libccd 2.1 ccdGJKIntersect on the 434-vertex hull (sim/lib/ccd_adapter)
//   ccd_mpr        libccd 2.1 ccdMPRIntersect on the same hull
//   fcl_gjk_hull   FCL (Debian libfcl-dev) collide(), Convex hull vs Convex obstacle (its GJK)
//   fcl_obbrss     FCL collide(), OBBRSS tree on the exact-zone mesh vs the Convex obstacle
// Times are wall-clock measurements of this machine: the time columns are NOT reproducible from
// (seed, run) (the answers are), so a merge of table2 shards is not byte-identical in them.
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <fcl/fcl.h>

#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/gjk/gjk.hpp"
#include "sim/lib/ccd_adapter.hpp"
#include "sim/studies/comau.hpp"
#include "sim/studies/config.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/table3_core.hpp"

namespace dz::sim {
namespace {

using Obstacle = SampledHull<double, 4, 12>;  // 2 + 2*4*12 = 98 vertices before the affine map
constexpr int kMethods = 6;
const char* kMethodNames[kMethods] = {"analytic_gjk", "hull435_gjk", "ccd_gjk", "ccd_mpr",
                                      "fcl_gjk_hull", "fcl_obbrss"};
// Paper's Table II (FCL, us): GJK on the convex hull and the OBB tree.
constexpr double kPaperGjkHull[2] = {28, 11};
constexpr double kPaperObb[2] = {37, 29};

struct Table2Opts {
  long reps{50};
  double Tb{0.2823};
};

std::vector<std::string> table2_columns() {
  std::vector<std::string> c = {"link", "n_obstacle_vertices", "n_hull_vertices", "n_mesh_triangles"};
  for (const char* m : kMethodNames) {
    c.push_back(std::string("collides_") + m);
    c.push_back(std::string("us_") + m);
  }
  return c;
}

struct PolyShape {  // our vertex-list support over a std::vector (obstacle and hull for GJK)
  std::vector<Vec3<double>> v;
  Vec3<double> c{Vec3<double>::Zero()};
  Vec3<double> support(const Vec3<double>& d) const {
    std::size_t best = 0;
    double h = v[0].dot(d);
    for (std::size_t i = 1; i < v.size(); ++i) {
      const double x = v[i].dot(d);
      if (x > h) { h = x; best = i; }
    }
    return v[best];
  }
  Vec3<double> center() const { return c; }
};

template <class Mesh>
std::shared_ptr<fcl::Convexd> fcl_convex(const std::vector<Vec3<double>>& verts) {
  auto v = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const auto& p : verts) v->emplace_back(p.x(), p.y(), p.z());
  auto f = std::make_shared<std::vector<int>>();
  for (const auto& t : Mesh::triangles()) {
    f->push_back(3);
    for (int k = 0; k < 3; ++k) f->push_back(int(t[k]));
  }
  return std::make_shared<fcl::Convexd>(v, int(Mesh::kTriangles), f);
}

template <class F>
double time_us(long reps, F&& f, bool& answer) {
  const auto t0 = std::chrono::steady_clock::now();
  bool a = false;
  for (long r = 0; r < reps; ++r) a = f();
  const auto t1 = std::chrono::steady_clock::now();
  answer = a;
  return std::chrono::duration<double, std::micro>(t1 - t0).count() / double(reps);
}

RunOutput run_table2(const Table2Opts& o, RunRng& rng) {
  LinkState<double> links[kMaxJoints + 1];
  DangerZone<double> z;
  int link = -1;
  for (int draw = 0; draw < 1000 && link < 0; ++draw) {  // bound: 1000 draws
    JV q, qd;
    random_joint_state(comau_chain(), [&] { return rng.u01(); }, q, qd);
    const std::size_t nl = comau_links(q, qd, links);
    const int i = int(rng.uniform_int(1, long(nl) - 1));  // link 1 never moves its base point
    if (make_danger_zone(links[i], o.Tb, 1.0, z) != Status::Ok) continue;
    if (std::max(z.R_a, z.R_b) > 0.05) link = i;
  }
  if (link < 0) throw std::runtime_error("no moving link found");
  thread_local SampledHull435<double> hull;
  thread_local ExactMeshDefault<double> mesh;
  if (hull.build(z) != Status::Ok || mesh.build(z, links[link], o.Tb, 1.0) != Status::Ok)
    throw std::runtime_error("zone construction failed");
  // Obstacle: unit-ball polytope, then a random ellipsoid map, placed along a random direction u
  // at the zone's support distance plus s * (largest semi-axis), s ~ U[-0.5, 1.5] (~half collide).
  DangerZone<double> ball;
  ball.R_a = ball.R_b = 1.0;
  thread_local Obstacle unit;
  if (unit.build(ball) != Status::Ok) throw std::runtime_error("obstacle construction failed");
  const Eigen::Quaterniond rot(Eigen::Vector4d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                                               rng.uniform(-1, 1)).normalized());
  const Vec3<double> axes(rng.uniform(0.05, 0.3), rng.uniform(0.05, 0.3), rng.uniform(0.05, 0.3));
  Vec3<double> u(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  u.normalize();
  const double ext = axes.maxCoeff();
  const Vec3<double> c0 = z.center();
  const Vec3<double> center = c0 + u * ((z.support(u) - c0).dot(u) + ext * rng.uniform(-0.5, 1.5));
  PolyShape obs;
  for (const auto& p : unit.vertex) obs.v.push_back(center + rot * axes.cwiseProduct(p));
  obs.c = center;
  PolyShape hv;
  for (const auto& p : hull.vertex) hv.v.push_back(p);
  hv.c = z.center();
  std::vector<Vec3<double>> mv(mesh.vertex, mesh.vertex + ExactMeshDefault<double>::kVertices);
  // FCL objects (built once; only collide() is timed).
  auto fobs = fcl_convex<Obstacle>(obs.v);
  auto fhull = fcl_convex<SampledHull435<double>>(hv.v);
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  {
    std::vector<fcl::Vector3d> pts;
    for (const auto& p : mv) pts.emplace_back(p.x(), p.y(), p.z());
    std::vector<fcl::Triangle> tris;
    for (const auto& t : ExactMeshDefault<double>::triangles()) tris.emplace_back(t[0], t[1], t[2]);
    bvh->beginModel();
    bvh->addSubModel(pts, tris);
    bvh->endModel();
  }
  fcl::CollisionObjectd o_obs(fobs), o_hull(fhull), o_mesh(bvh);
  const CcdShape c_hull = make_ccd_shape(hv), c_obs = make_ccd_shape(obs);
  bool ans[kMethods];
  double us[kMethods];
  us[0] = time_us(o.reps, [&] { return gjk_intersect<double>(z, obs).collides(); }, ans[0]);
  us[1] = time_us(o.reps, [&] { return gjk_intersect<double>(hv, obs).collides(); }, ans[1]);
  us[2] = time_us(o.reps, [&] { return ccd_gjk(c_hull, c_obs).collides; }, ans[2]);
  us[3] = time_us(o.reps, [&] { return ccd_mpr(c_hull, c_obs).collides; }, ans[3]);
  auto fcl_query = [&](const fcl::CollisionObjectd& a) {
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    fcl::collide(&a, &o_obs, req, res);
    return res.isCollision();
  };
  us[4] = time_us(o.reps, [&] { return fcl_query(o_hull); }, ans[4]);
  us[5] = time_us(o.reps, [&] { return fcl_query(o_mesh); }, ans[5]);
  CsvRow row = {cell(long(link) + 1), cell(long(obs.v.size())), cell(long(hv.v.size())),
                cell(long(ExactMeshDefault<double>::kTriangles))};
  for (int m = 0; m < kMethods; ++m) {
    row.push_back(cell(long(ans[m])));
    row.push_back(cell(us[m]));
  }
  RunOutput out;
  out.tables.push_back({row});
  return out;
}

void finalize_table2(const CampaignData& d, const std::string& dir, bool plots) {
  const CampaignTable& t = d.table("queries");
  nlohmann::ordered_json j;
  j["study"] = "table2";
  j["runs"] = d.runs;
  j["seed"] = d.seed;
  j["config"] = d.config;
  Stats st[kMethods];
  long collide[kMethods] = {};
  long disagree_hull = 0;  // hull435 must collide whenever the analytic zone does (it contains it)
  for (int m = 0; m < kMethods; ++m) {
    std::vector<double> v;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      v.push_back(t.num(r, std::string("us_") + kMethodNames[m]));
      collide[m] += t.num(r, std::string("collides_") + kMethodNames[m]) > 0;
    }
    st[m] = stats_of(v);
  }
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    disagree_hull += t.num(r, "collides_analytic_gjk") > 0 && !(t.num(r, "collides_hull435_gjk") > 0);
  nlohmann::ordered_json methods;
  for (int m = 0; m < kMethods; ++m) {
    methods[kMethodNames[m]]["violations"] = m == 1 ? disagree_hull : 0;
    methods[kMethodNames[m]]["collisions"] = collide[m];
    methods[kMethodNames[m]]["us_per_query"] = stats_json(st[m]);
    methods[kMethodNames[m]]["ratio_to_fcl_gjk_hull"] = st[m].mean / st[4].mean;
  }
  methods["hull435_gjk"]["violations_definition"] = "queries where the analytic zone collides but its containing hull does not";
  j["methods"] = methods;
  j["paper_us"] = {{"fcl_gjk_hull", {{"mean", kPaperGjkHull[0]}, {"std", kPaperGjkHull[1]}}},
                   {"fcl_obb", {{"mean", kPaperObb[0]}, {"std", kPaperObb[1]}}}};
  std::string csv = "method,paper_mean_us,paper_std_us,mean_us,std_us,median_us,ratio_to_fcl_gjk_hull,collisions\n";
  std::string md = "# Table II: one collision query, danger zone vs convex obstacle (~100 vertices)\n\n";
  md += std::to_string(d.runs) + " random zone/obstacle pairs (seed " + std::to_string(d.seed) + "), " +
        std::to_string(d.config.value("reps", 0L)) + " repetitions per query; this machine, measured in one run.\n\n";
  md += "| method | paper (us) | ours mean +- std (us) | median | ratio to FCL GJK hull (same run) | collisions |\n|---|---|---|---|---|---|\n";
  for (int m = 0; m < kMethods; ++m) {
    std::string paper = "-";
    double pm = std::numeric_limits<double>::quiet_NaN(), ps = pm;
    if (m == 4) { pm = kPaperGjkHull[0]; ps = kPaperGjkHull[1]; }
    if (m == 5) { pm = kPaperObb[0]; ps = kPaperObb[1]; }
    if (m >= 4) paper = fixed(pm, 0) + " +- " + fixed(ps, 0) + (m == 5 ? " (OBB)" : "");
    csv += std::string(kMethodNames[m]) + "," + (m >= 4 ? cell(pm) : "") + "," + (m >= 4 ? cell(ps) : "") + "," +
           cell(st[m].mean) + "," + cell(st[m].std) + "," + cell(st[m].median) + "," + cell(st[m].mean / st[4].mean) +
           "," + cell(collide[m]) + "\n";
    md += std::string("| ") + kMethodNames[m] + " | " + paper + " | " + fixed(st[m].mean, 2) + " +- " + fixed(st[m].std, 2) +
          " | " + fixed(st[m].median, 2) + " | " + fixed(st[m].mean / st[4].mean, 3) + " | " + std::to_string(collide[m]) + " |\n";
  }
  md += "\nHull queries where the analytic zone collides but the (containing) hull does not: " +
        std::to_string(disagree_hull) + " (must be 0). Absolute times depend on the machine; compare the ratios.\n";
  write_text(dir, "table2.csv", csv);
  write_outputs(dir, j, md, "studies_table2.py", plots);
}

}  // namespace

Study make_table2(const Json& config) {
  StudyConfig c("table2", config);
  Table2Opts o;
  o.reps = c.get<long>("reps", o.reps);
  o.Tb = c.get<double>("Tb", o.Tb);
  if (o.reps < 1 || o.reps > 100000) throw cli::UsageError("table2: reps must be in [1, 100000]");
  Study s;
  s.name = "table2";
  s.config = c.finish();
  s.tables = {TableSpec{"queries", table2_columns()}};
  s.run = [o](long, RunRng& rng) { return run_table2(o, rng); };
  s.finalize = finalize_table2;
  return s;
}

}  // namespace dz::sim
