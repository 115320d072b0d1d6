// Host side of the certification vectors (docs/vectors.md): a `dz check` scenario -> one vector
// at the float level (the exact values the float core receives in `dz check`), its host float
// result, the cross-check against `dz check` itself, and the file framing.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/lib/json_fields.hpp"
#include "sim/lib/scenario_io.hpp"
#include "tests/vectors/vector_format.hpp"

namespace dz::sim {

// InputError if the scenario cannot be a vector: method sampled_libccd or closed_form (the
// target runs the certified GJK search only) or a chain that no longer validates in float.
void scenario_to_vector(const ScenarioSpec& s, std::uint32_t id, vec::SetTag set, vec::VectorInput& out);

// The host float build's result of a vector (tests/vectors/vector_run.hpp, the runner's source).
vec::VectorResult host_float_result(const vec::VectorInput& v);

// Empty if `r` equals `dz check`'s float output `check` (sim::run_check with scalar float)
// in every parity field, else the first differing field's name.
std::string compare_with_check(const vec::VectorResult& r, const Json& check);

// A whole file: header + records (vectors or results). One encoded payload per element.
std::vector<std::uint8_t> frame_file(std::uint32_t magic, const std::vector<std::vector<std::uint8_t>>& payloads);
// Splits a file into payloads; InputError naming the problem (magic, version, CRC, length).
std::vector<std::vector<std::uint8_t>> unframe_file(const std::vector<std::uint8_t>& bytes, std::uint32_t magic,
                                                    const std::string& what);

std::vector<std::uint8_t> encode_vector_payload(const vec::VectorInput& v, const vec::VectorResult& r);
std::vector<std::uint8_t> encode_result_payload(const vec::VectorResult& r);

std::vector<std::uint8_t> read_binary_file(const std::string& path);
void write_binary_file(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace dz::sim
