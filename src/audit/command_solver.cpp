// A solver under audit given as a command line (command_solver.hpp).
#include "audit/command_solver.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <mapfv/input_error.hpp>

#include "audit/command_template.hpp"
#include "audit/validation.hpp"
#include "io/text_files.hpp"
#include "process/subprocess.hpp"

namespace hocbs::audit {

namespace fs = std::filesystem;

namespace {

bool limit_status(const std::string& s) {
    return s == "timeout" || s == "node_limit" || s == "memory_limit" || s == "limit_reached";
}
bool unsolved_status(const std::string& s) {
    return s == "unsolved" || s == "infeasible" || s == "failed" || s == "failure" ||
           s == "no_solution" || limit_status(s);
}

}  // namespace

std::string format_seconds(double time_s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", time_s);
    std::string out = buf;
    while (!out.empty() && out.back() == '0') out.pop_back();
    if (!out.empty() && out.back() == '.') out.pop_back();
    return out;
}

double kill_grace_s(double time_s) { return std::max(1.0, 0.1 * time_s); }

std::string expand_command(const std::string& tmpl, const std::string& map, const std::string& scen,
                           int k, const std::string& out, double time_s) {
    return expand_template(
        tmpl, {{"map", process::shell_quote(map)},
               {"scen", process::shell_quote(scen)},
               {"k", std::to_string(k)},
               {"out", process::shell_quote(out)},
               {"time", format_seconds(time_s)},
               {"time_ceil", std::to_string(static_cast<long long>(std::ceil(time_s - 1e-9)))},
               {"time_ms", std::to_string(std::llround(time_s * 1000))}});
}

const std::vector<SolverPreset>& solver_presets() {
    using F = mapfv::PlanFormat;
    static const std::vector<SolverPreset> presets = {
        {"cbsh2rtc",
         "{bin} -m {map} -a {scen} -k {k} -t {time} --outputPaths={out}",
         F::cbsh,
         "@OTWGS",
         {"Timeout,"},
         "optimal"},
        {"eecbs",
         "{bin} -m {map} -a {scen} -k {k} -t {time} --suboptimality=1.2 --outputPaths={out}",
         F::cbsh,
         "@OTWGS",
         {"Timeout,"},
         "bounded:1.2"},
        // lacam3 reads -t as whole seconds (std::stoi): {time_ceil}.
        {"lacam3",
         "{bin} -m {map} -i {scen} -N {k} -t {time_ceil} -o {out}",
         F::lacam,
         "@T",
         {"solved=0"},
         "feasible"},
    };
    return presets;
}

const SolverPreset* find_preset(std::string_view name) {
    for (const SolverPreset& p : solver_presets())
        if (p.name == name) return &p;
    return nullptr;
}

std::string preset_names() {
    std::string names;
    for (const SolverPreset& p : solver_presets()) names += (names.empty() ? "" : ", ") + p.name;
    return names;
}

Solver command_solver(const CommandOptions& options) {
    for (const char* needed : {"{map}", "{scen}", "{out}"})
        if (options.command_template.find(needed) == std::string::npos)
            throw std::invalid_argument(
                std::string("the command template has no ") + needed +
                " placeholder (placeholders: {map} {scen} {k} {out} {time} {time_ceil} {time_ms})");
    expand_command(options.command_template, "m", "s", 1, "o",
                   options.timeout_s);  // unknown placeholders
    if (!(options.timeout_s > 0))
        throw std::invalid_argument("the per-run timeout must be positive");
    auto counter = std::make_shared<std::atomic<std::size_t>>(0);  // runs may be concurrent
    return [options, counter](const Instance& inst) {
        fs::path dir;
        for (;;) {
            dir = options.work_dir / ("run-" + std::to_string(++*counter));
            std::error_code ec;
            if (fs::create_directory(dir, ec)) break;
            if (ec)
                throw std::runtime_error(dir.string() +
                                         ": cannot create directory: " + ec.message());
        }
        const fs::path map = dir / "instance.map", scen = dir / "instance.scen",
                       out = dir / "plan.txt";
        write_text(map, map_text(inst));
        write_text(scen, scen_text(inst, "instance.map"));
        const std::string command =
            expand_command(options.command_template, map.string(), scen.string(), inst.num_agents(),
                           out.string(), options.timeout_s);
        const double deadline = options.timeout_s + kill_grace_s(options.timeout_s);
        const process::Outcome p =
            process::run_shell(command, dir / "solver.stdout", dir / "solver.stderr", deadline);
        Answer a;
        a.runtime_s = p.runtime_s;
        // The solver's own last words (the shell's would only say that it died).
        const std::string err = tail_lines(dir / "solver.stderr", 3);
        const std::string err_note = err.empty() ? "" : "; stderr: " + err;
        // A run without a plan is a timeout when it used its time or says it timed out.
        auto timed_out_by_itself = [&](const std::string& plan_text) -> std::string {
            if (p.runtime_s >= 0.95 * options.timeout_s)
                return "ran for " + format_seconds(p.runtime_s) + " s of its " +
                       format_seconds(options.timeout_s) + " s without a plan";
            const std::string out_text = read_small_file(dir / "solver.stdout") + "\n" +
                                         read_small_file(dir / "solver.stderr") + "\n" + plan_text;
            for (const std::string& m : options.timeout_markers)
                if (!m.empty() && out_text.find(m) != std::string::npos)
                    return "the solver reports its own timeout ('" + m + "') after " +
                           format_seconds(p.runtime_s) + " s";
            return "";
        };
        a.raw_output = read_small_file(out);
        a.output_name = "plan.txt";
        if (p.timed_out) {
            a.kind = Answer::Kind::kLimit;
            a.detail = "killed at " + format_seconds(p.runtime_s) + " s (its time " +
                       format_seconds(options.timeout_s) + " s plus a grace of " +
                       format_seconds(kill_grace_s(options.timeout_s)) + " s)";
        } else if (p.signaled) {
            a.kind = Answer::Kind::kCrash;
            a.detail = "killed by " + process::signal_name(p.code) + err_note;
        } else if (p.code > 128 && p.code < 128 + 65) {
            a.kind = Answer::Kind::kCrash;
            a.detail = "exit code " + std::to_string(p.code) + " (the shell's code for " +
                       process::signal_name(p.code - 128) + ")" + err_note;
        } else if (p.code == 126 || p.code == 127) {
            a.kind = Answer::Kind::kCrash;
            a.detail = "exit code " + std::to_string(p.code) + " (the command could not be run)" +
                       err_note;
        } else if (a.raw_output.find_first_not_of(" \t\r\n") == std::string::npos) {
            const std::string why = timed_out_by_itself(a.raw_output);
            a.kind = why.empty() ? Answer::Kind::kNoPlan : Answer::Kind::kLimit;
            a.detail = why.empty()
                           ? "exit code " + std::to_string(p.code) + ", no plan written" + err_note
                           : why;
        } else {
            try {
                mapfv::ReadOptions ro;
                ro.format = options.format;
                for (Cell c : inst.starts)
                    ro.starts.push_back({inst.grid.point(c).x, inst.grid.point(c).y});
                mapfv::Plan plan = mapfv::parse_plan(a.raw_output, "plan.txt", ro);
                const std::string status = plan.status.value_or("");
                if (unsolved_status(status) || plan.paths.empty()) {
                    const std::string why = timed_out_by_itself(a.raw_output);
                    a.kind = limit_status(status) || !why.empty() ? Answer::Kind::kLimit
                                                                  : Answer::Kind::kNoPlan;
                    a.detail = "exit code " + std::to_string(p.code) + ", plan file says " +
                               (status.empty() ? std::string("nothing (no paths)")
                                               : "\"" + status + "\"") +
                               (why.empty() ? "" : "; " + why);
                } else {
                    a.kind = Answer::Kind::kPlan;
                    a.plan = std::move(plan);
                    a.detail = "exit code " + std::to_string(p.code);
                }
            } catch (const mapfv::InputError& e) {
                a.kind = Answer::Kind::kUnreadable;
                a.detail = e.what();
            }
        }
        if (!options.keep_runs) {
            std::error_code ec;
            fs::remove_all(dir, ec);
        }
        return a;
    };
}

}  // namespace hocbs::audit
