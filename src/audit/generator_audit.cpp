// The generator audit (generator_audit.hpp).
#include "audit/generator_audit.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "audit/command_template.hpp"
#include "audit/lint.hpp"
#include "core/feasibility.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/text_files.hpp"
#include "process/subprocess.hpp"

namespace hocbs::audit {

namespace fs = std::filesystem;

namespace {

const char* const kPlaceholders[] = {"seed", "map", "scen", "k"};

std::string expand(const std::string& tmpl, const std::map<std::string, std::string>& values) {
    return expand_template(tmpl, values);
}

std::map<std::string, std::string> values_for(std::uint64_t seed, const fs::path& map,
                                              const fs::path& scen, int k) {
    std::map<std::string, std::string> v{{"seed", std::to_string(seed)},
                                         {"map", process::shell_quote(map.string())},
                                         {"scen", process::shell_quote(scen.string())}};
    if (k > 0) v["k"] = std::to_string(k);
    return v;
}

std::string read_all(const fs::path& p) {
    try {
        return read_file(p.string());
    } catch (const InputError&) {
        return {};
    }
}

// A name under `dir` that no file has yet: STEM.EXT, STEM-2.EXT, ...
fs::path fresh(const fs::path& dir, const std::string& stem, const std::string& ext) {
    for (int n = 1;; ++n) {
        const fs::path p = dir / (stem + (n == 1 ? "" : "-" + std::to_string(n)) + ext);
        if (!fs::exists(fs::symlink_status(p))) return p;
    }
}

}  // namespace

void check_generator_template(const std::string& command_template, int agents) {
    std::map<std::string, std::string> probe;
    for (const char* p : kPlaceholders) probe[p] = "x";
    if (agents <= 0) probe.erase("k");
    try {
        expand(command_template, probe);
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        if (agents <= 0 && what.find("{k}") != std::string::npos &&
            command_template.find("{k}") != std::string::npos)
            throw std::invalid_argument("the command template uses {k}: give --agents K");
        throw;
    }
    for (const char* needed : {"{map}", "{scen}"})
        if (command_template.find(needed) == std::string::npos)
            throw std::invalid_argument(
                std::string("the command template has no ") + needed +
                " placeholder: the generator must write the instance there");
}

GeneratorAuditReport audit_generator(const GeneratorAuditOptions& o) {
    check_generator_template(o.command_template, o.agents);
    const auto started = std::chrono::steady_clock::now();
    GeneratorAuditReport report;
    const std::size_t total = static_cast<std::size_t>(o.last_seed - o.first_seed + 1);
    std::size_t done = 0;
    for (std::uint64_t seed = o.first_seed;; ++seed) {
        SeedResult r;
        r.seed = seed;
        const fs::path dir = o.work_dir / ("seed-" + std::to_string(seed));
        fs::create_directories(dir);
        const fs::path map = dir / "instance.map", scen = dir / "instance.scen";
        const std::string command =
            expand(o.command_template, values_for(seed, map, scen, o.agents));
        auto defect = [&](const std::string& cls, const std::string& detail) {
            if (r.detail.count(cls)) return;
            r.defects.push_back(cls);
            r.detail[cls] = detail;
        };
        // One run: exit code, time, output files.
        auto run = [&](const char* which) -> bool {
            std::error_code ec;
            fs::remove(map, ec);
            fs::remove(scen, ec);
            const process::Outcome p =
                process::run_shell(command, dir / (std::string(which) + ".stdout"),
                                   dir / (std::string(which) + ".stderr"), o.timeout_s);
            r.runtime_s += p.runtime_s;
            const std::string err = tail_lines(dir / (std::string(which) + ".stderr"), 3);
            if (p.timed_out) {
                r.timed_out = true;
                return false;
            }
            if (p.signaled || p.code != 0) {
                defect("crash", (p.signaled ? "killed by " + process::signal_name(p.code)
                                            : "exit code " + std::to_string(p.code)) +
                                    (err.empty() ? "" : "; stderr: " + err));
                return false;
            }
            if (!fs::exists(map) || !fs::exists(scen) || fs::file_size(map) == 0 ||
                fs::file_size(scen) == 0) {
                defect("no_output",
                       std::string("no ") +
                           (!fs::exists(map) || fs::file_size(map) == 0 ? "map" : "scenario") +
                           " written at {" +
                           (!fs::exists(map) || fs::file_size(map) == 0 ? "map" : "scen") + "}" +
                           (err.empty() ? "" : "; stderr: " + err));
                return false;
            }
            return true;
        };
        std::string first_map, first_scen;
        if (run("first")) {
            first_map = read_all(map);
            first_scen = read_all(scen);
            // The checks on the instance.
            LintOptions lo;
            if (o.agents > 0) lo.k = o.agents;
            lo.map.blocked = o.blocked;
            lo.feasibility = false;
            const LintReport lint = lint_instance(map.string(), scen.string(), lo);
            for (const LintFinding& f : lint.findings)
                if (f.severity == Severity::kError) {
                    defect("lint", fs::path(f.file).filename().string() +
                                       (f.line > 0 ? ":" + std::to_string(f.line) : "") + ": " +
                                       f.message);
                    break;
                }
            const LintStats& s = lint.stats;
            if (o.expect.size && s.width > 0 &&
                (s.width != o.expect.size->first || s.height != o.expect.size->second))
                defect("size", std::to_string(s.width) + "x" + std::to_string(s.height) +
                                   ", expected " + std::to_string(o.expect.size->first) + "x" +
                                   std::to_string(o.expect.size->second));
            if (o.expect.agents && s.width > 0 && s.rows != *o.expect.agents)
                defect("agents", std::to_string(s.rows) + " agent rows, expected " +
                                     std::to_string(*o.expect.agents));
            if (o.expect.obstacles && s.cells > 0 &&
                std::fabs(s.obstacle_ratio - *o.expect.obstacles) >
                    o.expect.obstacle_tolerance + 1e-12)
                defect("obstacles", "obstacle ratio " + std::to_string(s.obstacle_ratio) +
                                        ", expected " + std::to_string(*o.expect.obstacles) +
                                        " +- " + std::to_string(o.expect.obstacle_tolerance));
            if (o.expect.solvable && lint.clean()) {
                try {
                    const Instance inst =
                        read_instance(map.string(), scen.string(), o.agents > 0 ? o.agents : s.rows,
                                      MapReadOptions{o.blocked});
                    const FeasibilityVerdict v = decide_feasibility(inst);
                    if (!v.feasible) defect("unsolvable", v.reason);
                } catch (const InputError& e) {
                    defect("lint", e.what());
                }
            }
            // Determinism: the same seed again, the same bytes.
            if (run("second")) {
                const std::string again_map = read_all(map), again_scen = read_all(scen);
                if (again_map != first_map || again_scen != first_scen)
                    defect("nondeterministic", std::string("a second run of seed ") +
                                                   std::to_string(seed) + " wrote a different " +
                                                   (again_map != first_map ? "map" : "scenario"));
            }
        }
        if (!r.defects.empty() && !o.keep_dir.empty()) {
            fs::create_directories(o.keep_dir);
            const std::string stem = "seed-" + std::to_string(seed);
            if (!first_map.empty()) {
                const fs::path m = fresh(o.keep_dir, stem, ".map");
                write_text(m, first_map);
                r.kept.push_back(m.string());
            }
            if (!first_scen.empty()) {
                const fs::path s = fresh(o.keep_dir, stem, ".scen");
                write_text(s, first_scen);
                r.kept.push_back(s.string());
            }
            std::string text = "seed " + std::to_string(seed) + "\ncommand: " + command + "\n";
            for (const std::string& cls : r.defects) text += cls + ": " + r.detail[cls] + "\n";
            const fs::path t = fresh(o.keep_dir, stem, ".txt");
            write_text(t, text);
            r.kept.push_back(t.string());
        }
        std::error_code ec;
        fs::remove_all(dir, ec);
        if (r.timed_out && r.defects.empty())
            ++report.timeouts;
        else if (r.defects.empty())
            ++report.clean;
        else
            ++report.defective;
        for (const std::string& cls : r.defects) {
            if (report.defect_count[cls]++ == 0) report.first_seed[cls] = seed;
        }
        report.seeds.push_back(std::move(r));
        ++done;
        if (o.on_progress) o.on_progress(seed, done, total);
        if (seed == o.last_seed) break;
    }
    report.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return report;
}

}  // namespace hocbs::audit
