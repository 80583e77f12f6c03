// The solver audit's adapters (C++ callables, hocbs variants, command lines) and the
// check of one answer against the validator and the oracle. See solver_audit.hpp;
// the campaigns are in campaign.cpp.
#include "audit/solver_audit.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <mapfv/input_error.hpp>

#include "audit/command_template.hpp"
#include "audit/validation.hpp"
#include "io/text_files.hpp"
#include "process/subprocess.hpp"

namespace hocbs::audit {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- expectations

std::optional<Expectation> parse_expectation(std::string_view text) {
    if (text == "optimal") return Expectation{Expectation::Kind::kOptimal, 1.0};
    if (text == "feasible") return Expectation{Expectation::Kind::kFeasible, 1.0};
    constexpr std::string_view prefix = "bounded:";
    if (text.substr(0, prefix.size()) != prefix) return std::nullopt;
    const std::string number(text.substr(prefix.size()));
    if (number.empty()) return std::nullopt;
    std::size_t used = 0;
    double w = 0;
    try {
        w = std::stod(number, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used != number.size() || !std::isfinite(w) || w < 1.0) return std::nullopt;
    return Expectation{Expectation::Kind::kBounded, w};
}

std::string to_string(const Expectation& e) {
    switch (e.kind) {
        case Expectation::Kind::kOptimal:
            return "optimal";
        case Expectation::Kind::kFeasible:
            return "feasible";
        case Expectation::Kind::kBounded: {
            std::ostringstream out;
            out << "bounded:" << e.bound;
            return out.str();
        }
    }
    return "?";
}

// ---------------------------------------------------------------- adapters

Answer plan_answer(const Plan& plan, const Grid& grid) {
    Answer a;
    a.kind = Answer::Kind::kPlan;
    a.plan = to_mapfv(plan, grid);
    a.plan.status = "solved";
    return a;
}

Solver plan_solver(std::function<std::optional<Plan>(const Instance&)> solve) {
    return [solve = std::move(solve)](const Instance& inst) {
        const auto started = std::chrono::steady_clock::now();
        std::optional<Plan> plan = solve(inst);
        Answer a;
        if (plan)
            a = plan_answer(*plan, inst.grid);
        else
            a.detail = "the solver returned no plan";
        a.runtime_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return a;
    };
}

Solver variant_solver(const SolverConfig& config, const Limits& limits, double time_per_agent_s) {
    return [config, limits, time_per_agent_s](const Instance& inst) {
        Limits run = limits;
        if (time_per_agent_s > 0) {
            const double scaled = time_per_agent_s * std::max(1, inst.num_agents());
            run.time_s = run.time_s > 0 ? std::min(run.time_s, scaled) : scaled;
        }
        const Result r = solve(inst, config, run);
        Answer a;
        switch (r.status) {
            case SolveStatus::kOptimal:
                a = plan_answer(r.plan, inst.grid);
                a.plan.status = "optimal";
                a.plan.soc = r.soc;
                a.plan.makespan = r.makespan;
                break;
            case SolveStatus::kInfeasible:
                a.kind = Answer::Kind::kNoPlan;
                a.detail = "reported infeasible" +
                           (r.reason.empty() ? std::string() : " (" + r.reason + ")");
                break;
            default:
                a.kind = Answer::Kind::kLimit;
                a.lower_bound = r.lower_bound;
                a.detail = std::string(to_string(r.status)) + ", lower bound " +
                           std::to_string(r.lower_bound);
                break;
        }
        a.runtime_s = r.runtime_s;
        return a;
    };
}

// ---------------------------------------------------------------- command lines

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

// ---------------------------------------------------------------- checks

const char* to_string(Verdict v) {
    switch (v) {
        case Verdict::kPassed:
            return "passed";
        case Verdict::kTimeout:
            return "timeout";
        case Verdict::kSkipped:
            return "skipped";
        case Verdict::kCrash:
            return "crash";
        case Verdict::kUnreadable:
            return "garbage";
        case Verdict::kNoPlan:
            return "no_plan";
        case Verdict::kPlanForInfeasible:
            return "plan_for_infeasible";
        case Verdict::kInvalid:
            return "invalid";
        case Verdict::kSuboptimal:
            return "suboptimal";
        case Verdict::kUnsoundBound:
            return "unsound_bound";
        case Verdict::kIncomplete:
            return "incomplete";
    }
    return "?";
}

bool is_failure(Verdict v) {
    return v != Verdict::kPassed && v != Verdict::kTimeout && v != Verdict::kSkipped;
}

mapfv::OracleResult run_oracle(const Instance& instance) {
    mapfv::OracleOptions options;
    options.max_joint_states = 10'000'000;
    options.max_expansions = 2'000'000;
    return mapfv::solve_optimal(to_mapfv(instance), options);
}

Check check_answer(const Instance& inst, Answer answer, const mapfv::OracleResult& oracle,
                   const Expectation& expectation) {
    Check c;
    c.answer = std::move(answer);
    c.oracle = oracle;
    const Answer& a = c.answer;
    const bool solvable = oracle.status == mapfv::OracleStatus::optimal;
    const bool infeasible = oracle.status == mapfv::OracleStatus::infeasible;
    const std::string opt = solvable ? std::to_string(oracle.soc) : "?";
    auto set = [&](Verdict v, std::string message) {
        c.verdict = v;
        c.message = std::move(message);
        return c;
    };
    switch (a.kind) {
        case Answer::Kind::kCrash:
            return set(Verdict::kCrash, "crashed: " + a.detail);
        case Answer::Kind::kUnreadable:
            return set(Verdict::kUnreadable, "wrote garbage instead of a plan: " + a.detail);
        case Answer::Kind::kLimit:
        case Answer::Kind::kNoPlan:
            if (solvable && a.lower_bound && *a.lower_bound > oracle.soc)
                return set(Verdict::kUnsoundBound,
                           "claimed lower bound " + std::to_string(*a.lower_bound) +
                               " is above the optimum " + opt + " (" + a.detail + ")");
            // Without a plan for an instance that has none: saying so passes; stopping at
            // a limit there is a timeout (CBS-style solvers cannot prove infeasibility
            // in general, but a limit decided nothing).
            if (infeasible && a.kind == Answer::Kind::kLimit)
                return set(Verdict::kTimeout,
                           "limit reached on an instance without solution: " + a.detail);
            if (infeasible)
                return set(Verdict::kPassed,
                           "no plan (" + a.detail + "), and the oracle proves there is none");
            if (a.kind == Answer::Kind::kLimit) {
                if (solvable && expectation.complete)
                    return set(Verdict::kIncomplete,
                               "stopped (" + a.detail + ") on a solvable instance, optimum " + opt);
                return set(Verdict::kTimeout, "limit reached: " + a.detail);
            }
            if (solvable)
                return set(Verdict::kNoPlan,
                           "no plan (" + a.detail + "), but the oracle finds one with SOC " + opt);
            return set(Verdict::kSkipped, "no plan; the oracle cannot decide: " + oracle.message);
        case Answer::Kind::kPlan:
            break;
    }
    mapfv::CheckOptions options;
    options.max_violations = 0;
    options.check_plan_claims = true;
    c.report = mapfv::check_plan(to_mapfv(inst), a.plan, options);
    if (solvable) c.report.optimal_soc = oracle.soc;
    const std::string violation = first_violation(c.report);
    if (infeasible)
        return set(Verdict::kPlanForInfeasible,
                   "returned a plan for an instance without solution (" + oracle.message + ")" +
                       (violation.empty() ? "" : "; the validator: " + violation));
    if (!c.report.valid()) return set(Verdict::kInvalid, "invalid plan: " + violation);
    const long long soc = c.report.soc.value_or(-1);
    const std::string got = "SOC " + std::to_string(soc);
    if (!solvable)
        return set(Verdict::kSkipped,
                   "valid plan (" + got + "); the oracle cannot decide: " + oracle.message);
    if (soc < oracle.soc)
        return set(Verdict::kInvalid, "valid plan with " + got + " below the oracle's optimum " +
                                          opt + " (a validator or oracle bug: please report)");
    switch (expectation.kind) {
        case Expectation::Kind::kOptimal:
            if (soc != oracle.soc)
                return set(Verdict::kSuboptimal, got + " but the optimum is " + opt);
            return set(Verdict::kPassed, "optimal, " + got);
        case Expectation::Kind::kBounded:
            if (static_cast<double>(soc) >
                expectation.bound * static_cast<double>(oracle.soc) + 1e-9)
                return set(Verdict::kSuboptimal, got + " is above " +
                                                     to_string(expectation).substr(8) +
                                                     " x the optimum " + opt);
            return set(Verdict::kPassed, got + " within the bound (optimum " + opt + ")");
        case Expectation::Kind::kFeasible:
            return set(Verdict::kPassed, "valid, " + got + " (optimum " + opt + ")");
    }
    return c;
}

std::vector<std::pair<std::string, Solver>> variant_solvers(const std::vector<std::string>& names,
                                                            const Limits& limits,
                                                            double time_per_agent_s) {
    std::vector<std::pair<std::string, Solver>> out;
    for (const std::string& name : names) {
        std::string why;
        const std::optional<SolverConfig> config = config_from_name(name, &why);
        if (!config) throw std::invalid_argument("unknown solver variant '" + name + "': " + why);
        out.emplace_back(config->name(), variant_solver(*config, limits, time_per_agent_s));
    }
    return out;
}

}  // namespace hocbs::audit
