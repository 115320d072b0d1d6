// Runs one parsed scenario of `dz check` through the certified δ-search (or the closed-form
// oracle, or the sampled hull + libccd pipeline) and formats the result object of
// docs/scenario-format.md. compute_ns is the median over `repeat` runs of the δ computation
// alone (steady_clock, in-process); parsing and obstacle-set construction are not timed.
#pragma once
#include "sim/lib/json_fields.hpp"
#include "sim/lib/scenario_io.hpp"

namespace dz::sim {

// Throws InputError only for inputs it cannot represent. An obstacle that ObstacleSet::add_*
// refuses is a result: "status" is that refusal, "rejected_obstacle" its index, delta = 0.
// A non-Ok safety Status is a result, not an exception: "status" != "ok" and delta = 0.
Json run_check(const ScenarioSpec& s);

// {"error": message} (plus "id" when known) for a bad input line.
Json error_object(const std::string& message, const Json& id);

}  // namespace dz::sim
