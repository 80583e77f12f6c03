// `hocbs lint`: everything a MovingAI instance (a .map and a .scen) can get wrong,
// each finding with its file, line and severity, plus statistics. Unlike the readers,
// which stop at the first error, the linter reports every problem it can find; an
// instance whose first k rows lint clean reads and solves (docs/instances.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/feasibility.hpp"
#include "io/movingai.hpp"

namespace hocbs::audit {

enum class Severity { kError, kWarning, kInfo };
const char* to_string(Severity s);  // "error", "warning", "info"

struct LintFinding {
    Severity severity = Severity::kError;
    std::string file;
    int line = 0;             // 1-based; 0 when the finding is not about one line
    std::string code;         // a stable identifier, e.g. "start-blocked", "infeasible"
    std::string message;      // one sentence, coordinates as (x,y)
    std::vector<int> agents;  // the agents it is about (0-based), if any
};

struct LintStats {
    int width = 0, height = 0;
    long long cells = 0, free_cells = 0;
    double obstacle_ratio = 0;
    int components = 0;               // 4-connected components of the free cells
    int rows = 0;                     // agent rows in the scenario
    int agents = 0;                   // the first k of them
    double agent_density = 0;         // agents / free cells
    long long sum_of_distances = -1;  // of the first k agents (-1: not computed)
};

struct LintReport {
    std::vector<LintFinding> findings;
    LintStats stats;
    bool unreadable = false;  // a file could not be opened or read at all (exit 2)

    bool clean() const;  // no error (warnings and infos allowed)
    int errors() const;
    int warnings() const;
};

struct LintOptions {
    std::optional<int> k;  // the first k rows are the agents (default: every row)
    MapReadOptions map;
    // Decide feasibility exactly (the pebble-motion test) when the rows are clean.
    bool feasibility = true;
    // The motion model of the feasibility test: hocbs's (rotations of 3+ agents
    // allowed), or the validator's --forbid-rotations / --forbid-following model.
    MotionModel motion = MotionModel::kRotations;
};

LintReport lint_instance(const std::string& map_path, const std::string& scen_path,
                         const LintOptions& options = {});

}  // namespace hocbs::audit
