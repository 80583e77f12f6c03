// `hocbs audit generator`: fuzzing someone else's instance generator. For each seed,
// the user's command writes an instance ({map}, {scen}); the audit checks that it
// exits cleanly in time, that the instance lints clean (audit/lint.hpp), that the same
// seed gives the same bytes, that it is solvable (the exact feasibility test) when
// asked, and the parameters the user states (size, agents, obstacle ratio). It keeps
// going after a failure and keeps the failing instances.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hocbs::audit {

struct GeneratorExpectations {
    bool solvable = false;                    // --expect solvable
    std::optional<std::pair<int, int>> size;  // --expect-size WxH
    std::optional<int> agents;                // --expect-agents K: exactly K agent rows
    std::optional<double> obstacles;          // --expect-obstacles R (blocked / cells)
    double obstacle_tolerance = 0.01;         // |ratio - R| allowed
};

struct GeneratorAuditOptions {
    std::string command_template;  // with {seed} {map} {scen} {k}
    std::uint64_t first_seed = 1, last_seed = 10;
    int agents = 0;         // {k}; 0: not given ({k} then is refused)
    double timeout_s = 10;  // per run
    GeneratorExpectations expect;
    std::filesystem::path work_dir;  // scratch (must exist)
    std::filesystem::path keep_dir;  // "" or where failing instances are kept
    std::string blocked = "@OTW";    // map characters that are obstacles
    std::function<void(std::uint64_t seed, std::size_t done, std::size_t total)> on_progress;
};

// The outcome of one seed: "clean", "timeout", or a defect class ("crash",
// "no_output", "lint", "nondeterministic", "unsolvable", "size", "agents",
// "obstacles"); `defects` lists every class found, `detail` says what, per class.
struct SeedResult {
    std::uint64_t seed = 0;
    std::vector<std::string> defects;
    std::map<std::string, std::string> detail;
    bool timed_out = false;
    double runtime_s = 0;
    std::vector<std::string> kept;  // files kept for this seed
    bool clean() const { return defects.empty() && !timed_out; }
};

struct GeneratorAuditReport {
    std::vector<SeedResult> seeds;
    std::map<std::string, std::size_t> defect_count;  // class -> seeds with it
    std::map<std::string, std::uint64_t> first_seed;  // class -> the first seed with it
    std::size_t clean = 0, timeouts = 0, defective = 0;
    double elapsed_s = 0;
};

// The placeholders a template may use; every other {name} is refused.
// Throws std::invalid_argument for an unknown placeholder, a template without {map}
// and {scen}, or {k} without options.agents.
void check_generator_template(const std::string& command_template, int agents);

// Runs the audit (throws std::invalid_argument on a bad template, as above).
GeneratorAuditReport audit_generator(const GeneratorAuditOptions& options);

}  // namespace hocbs::audit
