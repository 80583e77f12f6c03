// Writers for the plan formats of docs/formats.md: this project's JSON result,
// the lacam/pibt2 result file (read by mapf-visualizer), CBSH2-RTC/EECBS paths
// ((row, column) order) and MAPF Tracker action strings. The JSON writer is the one
// place that names the result keys.
#pragma once

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "core/instance.hpp"
#include "core/result.hpp"

namespace hocbs {

enum class PlanFormat { kJson, kLacam, kCbsh, kTracker };
// "json", "lacam", "cbsh", "tracker" -> format; nullopt otherwise.
std::optional<PlanFormat> plan_format_from_name(const std::string& name);

// The result as JSON: status, solver, unsafe, soc, makespan, lower_bound, runtime_s,
// reason, stats {...}, paths [[[x,y],...],...] (paths only when solved).
nlohmann::json result_to_json(const Result& result, const Instance& instance);

void write_plan(std::ostream& out, PlanFormat format, const Result& result,
                const Instance& instance);

// MAPF Tracker action string of one path: "r2dw3l" ('d' is y+1), trailing waits trimmed.
std::string tracker_actions(const Path& path, const Grid& grid);

}  // namespace hocbs
