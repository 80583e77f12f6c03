// A solver under audit given as a shell command line (`hocbs audit solver --cmd`):
// the template with its placeholders, each run in a scratch directory with a deadline
// (process/subprocess.hpp), its plan read in any format; and the presets of solvers
// people audit (CBSH2-RTC, EECBS, lacam3).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <mapfv/plan.hpp>

#include "audit/solver_audit.hpp"

namespace hocbs::audit {

// An external program, by a shell command template with the placeholders {map},
// {scen}, {k}, {out}, {time} (the per-run time in seconds, exactly: "0.2", "1.5",
// "10"), {time_ceil} (rounded up to whole seconds, for programs that read an integer)
// and {time_ms} (milliseconds); "{{" and "}}" are literal braces and any other
// placeholder is refused. Each run gets fresh files in a new directory under work_dir;
// the command runs under /bin/sh in a process group of its own, killed (with anything
// it started) at the time plus a grace of max(1 s, 10 %).
// Answers: a plan in `out` (format auto-detected unless given). No plan is a limit
// (a timeout, never a failure) when the run was killed, when it ran for at least 95 %
// of its time, or when its output (stdout, stderr or `out`) has one of the
// `timeout_markers`; otherwise "no plan" (a JSON or lacam plan saying it is unsolved,
// or an empty or missing file). Killed by a signal or by the shell's 128+N codes, or
// the command could not run: crash (with the last lines of the solver's stderr).
struct CommandOptions {
    std::string command_template;
    mapfv::PlanFormat format = mapfv::PlanFormat::automatic;
    double timeout_s = 10;
    std::filesystem::path work_dir;  // required; must exist
    bool keep_runs = false;          // keep each run's directory (default: removed)
    // What the solver prints when it stops at its own limit without a plan
    // (CBSH2-RTC and EECBS: "Timeout,"; lacam: "solved=0").
    std::vector<std::string> timeout_markers = {"Timeout,", "solved=0"};
};
// The grace after {time} before a run is killed: max(1 s, 10 % of the time).
double kill_grace_s(double time_s);
// Throws std::invalid_argument for a template without {map}, {scen} or {out}, or with
// an unknown placeholder.
Solver command_solver(const CommandOptions& options);
// The template with its placeholders replaced (paths shell-quoted when needed); throws
// std::invalid_argument for an unknown placeholder.
std::string expand_command(const std::string& command_template, const std::string& map,
                           const std::string& scen, int k, const std::string& out, double time_s);
// "0.2", "1.5", "10": seconds as the {time} placeholder gives them (milliseconds at most).
std::string format_seconds(double time_s);

// Ready-made settings for solvers people audit (`--preset`): the command template
// (with {bin}, the program's path), the plan format, the blocked map characters the
// solver uses, its timeout markers and what it promises.
struct SolverPreset {
    std::string name;              // "cbsh2rtc", "eecbs", "lacam3"
    std::string command_template;  // with {bin}
    mapfv::PlanFormat format;
    std::string blocked;  // map characters it treats as obstacles
    std::vector<std::string> timeout_markers;
    std::string expect;  // "optimal", "bounded:1.2", "feasible"
};
const std::vector<SolverPreset>& solver_presets();
const SolverPreset* find_preset(std::string_view name);
// "cbsh2rtc, eecbs, lacam3": the presets' names, for messages.
std::string preset_names();

}  // namespace hocbs::audit
