// Internal: one reader and one writer per plan format (plan.cpp dispatches).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mapfv/plan.hpp"

namespace mapfv::detail {

/// A JSON object (hocbs plan) or a JSON list of strings (MAPF Tracker).
Plan parse_json_plan(std::string_view text, const std::string& file, const ReadOptions& options);
Plan parse_lacam_plan(std::string_view text, const std::string& file);
Plan parse_cbsh_plan(std::string_view text, const std::string& file);
/// Plain lines, a YAML list, or CSV (with a "solution_plan" header or without).
Plan parse_tracker_plan(std::string_view text, const std::string& file, const ReadOptions& options);

/// One action string per agent, each with the line it came from.
struct TrackerString {
    std::string text;
    std::size_t line;
};
Plan tracker_plan_from_strings(const std::vector<TrackerString>& strings, const std::string& file,
                               const ReadOptions& options);

std::string write_json_plan(const Plan& plan);
std::string write_lacam_plan(const Plan& plan, const WriteOptions& options);
std::string write_cbsh_plan(const Plan& plan);
std::string write_tracker_plan(const Plan& plan, const WriteOptions& options);

/// SOC and makespan with each path's last cell taken as its goal (for writers).
std::pair<std::int64_t, std::int64_t> soc_and_makespan_to_last_cells(const Plan& plan);

}  // namespace mapfv::detail
