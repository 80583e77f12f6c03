// Small builders shared by the validator tests: instances from rows, plans from
// paths, and the messages of a check.
#pragma once

#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "mapfv/mapfv.hpp"

namespace mapfv {
// So that Catch prints cells in failed assertions.
inline std::ostream& operator<<(std::ostream& os, Cell c) { return os << to_string(c); }
}  // namespace mapfv

namespace vtest {

using mapfv::Cell;
using mapfv::Path;

inline mapfv::Instance instance(const std::vector<std::string>& rows, std::vector<Cell> starts,
                                std::vector<Cell> goals, const mapfv::MapOptions& options = {}) {
    mapfv::Instance in;
    in.grid = mapfv::Grid::from_rows(rows, options);
    in.starts = std::move(starts);
    in.goals = std::move(goals);
    return in;
}

inline mapfv::Plan plan_of(std::vector<Path> paths) {
    mapfv::Plan p;
    p.paths = std::move(paths);
    return p;
}

/// The first violation's message, or "valid".
inline std::string first(const mapfv::Instance& in, const mapfv::Plan& plan,
                         mapfv::CheckOptions options = {}) {
    options.max_violations = 1;
    const mapfv::Report r = mapfv::check_plan(in, plan, options);
    return r.valid() ? "valid" : r.violations.front().message;
}

inline std::vector<std::string> all(const mapfv::Instance& in, const mapfv::Plan& plan,
                                    mapfv::CheckOptions options = {}) {
    options.max_violations = 0;
    std::vector<std::string> out;
    for (const auto& v : mapfv::check_plan(in, plan, options).violations) out.push_back(v.message);
    return out;
}

/// The message of the InputError thrown by f, or "no error".
template <class F>
std::string input_error(F&& f) {
    try {
        f();
    } catch (const mapfv::InputError& e) {
        return e.what();
    }
    return "no error";
}

/// HOCBS_BENCHMARKS from the environment (set by ctest), or "" if absent.
/// A cell's index on the grid, as an int (the certificate searches' node index).
inline int idx(const mapfv::Grid& g, Cell c) { return static_cast<int>(g.index(c)); }

inline std::string benchmarks_dir() {
    const char* d = std::getenv("HOCBS_BENCHMARKS");
    return d == nullptr ? "" : d;
}

}  // namespace vtest
