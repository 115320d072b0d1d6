// State-invariant triangle list shared by the sampled hull (b) and the exact mesh (c)
// (Algorithm 1 line 24, "TriangleList", computed once; here at compile time).
// Vertex layout ("UV sphere" along the zone axis): index 0 = pole a, then NRings rings of
// NSectors vertices each, ordered from pole a towards pole b, index 1 + m*NSectors + j for ring m
// and sector j, and the last index = pole b. Triangles are counter-clockwise seen from outside
// when sector angles increase from s towards t and rings advance towards +n (frame (s, t, n)).
// Topology: closed orientable surface, V = 2 + NRings*NSectors, F = 2*NRings*NSectors = 2V - 4.
#pragma once
#include <cstddef>
#include <cstdint>

namespace dz {

template <std::size_t NRings, std::size_t NSectors>
struct UvTopology {
  static_assert(NRings >= 1 && NSectors >= 3, "a closed UV mesh needs a ring of >= 3 vertices");
  static constexpr std::size_t kVertices = 2 + NRings * NSectors;
  static constexpr std::size_t kTriangles = 2 * NRings * NSectors;
  static_assert(kVertices <= 65535u, "indices are 16-bit");
  std::uint16_t t[kTriangles][3]{};
};

namespace uv_detail {
constexpr std::uint16_t idx(std::size_t i) { return static_cast<std::uint16_t>(i); }
}  // namespace uv_detail

template <std::size_t NRings, std::size_t NSectors>
constexpr UvTopology<NRings, NSectors> make_uv_topology() {
  using uv_detail::idx;
  UvTopology<NRings, NSectors> r{};
  const std::size_t pole_b = 1 + NRings * NSectors;
  std::size_t f = 0;
  for (std::size_t j = 0; j < NSectors; ++j) {  // bound: NSectors (fan around pole a)
    const std::size_t j1 = (j + 1) % NSectors;
    r.t[f][0] = idx(0);
    r.t[f][1] = idx(1 + j1);
    r.t[f][2] = idx(1 + j);
    ++f;
  }
  for (std::size_t m = 0; m + 1 < NRings; ++m) {  // bound: NRings - 1 bands
    for (std::size_t j = 0; j < NSectors; ++j) {  // bound: NSectors quads per band
      const std::size_t j1 = (j + 1) % NSectors;
      const std::size_t a = 1 + m * NSectors + j, b = 1 + m * NSectors + j1;
      const std::size_t c = 1 + (m + 1) * NSectors + j1, d = 1 + (m + 1) * NSectors + j;
      r.t[f][0] = idx(a); r.t[f][1] = idx(b); r.t[f][2] = idx(c);
      ++f;
      r.t[f][0] = idx(a); r.t[f][1] = idx(c); r.t[f][2] = idx(d);
      ++f;
    }
  }
  const std::size_t last = 1 + (NRings - 1) * NSectors;
  for (std::size_t j = 0; j < NSectors; ++j) {  // bound: NSectors (fan around pole b)
    const std::size_t j1 = (j + 1) % NSectors;
    r.t[f][0] = idx(last + j);
    r.t[f][1] = idx(last + j1);
    r.t[f][2] = idx(pole_b);
    ++f;
  }
  return r;
}

// The table, built once by the compiler (no run-time construction, no allocation).
template <std::size_t NRings, std::size_t NSectors>
struct UvTable {
  static constexpr UvTopology<NRings, NSectors> kTable = make_uv_topology<NRings, NSectors>();
};

}  // namespace dz
