// The hocbs subcommands. Each add_* registers its options on the app and returns the
// action to run when that subcommand was chosen; the action returns the exit code.
// Only the CLI prints or chooses exit codes.
#pragma once

#include <functional>
#include <iostream>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

namespace hocbs::cli {

using Action = std::function<int()>;

// Exit codes shared by all subcommands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // a check failed (audit, validation)
inline constexpr int kExitBadInput = 2;    // unreadable input, bad arguments
inline constexpr int kExitLimit = 3;       // a time or node limit was reached
inline constexpr int kExitInfeasible = 4;  // proven to have no solution

// Prints "hocbs: MESSAGE" on stderr; returns kExitBadInput.
inline int bad_input(const std::string& message) {
    std::cerr << "hocbs: " << message << '\n';
    return kExitBadInput;
}

Action add_info(CLI::App& app);
Action add_solve(CLI::App& app);
Action add_gen(CLI::App& app);
Action add_bench(CLI::App& app);
Action add_audit(CLI::App& app);
Action add_render(CLI::App& app);
Action add_convert(CLI::App& app);
Action add_lint(CLI::App& app);
// The subcommands of `audit`, one file each (cli/audit_*.cpp): each registers its
// options under `audit` and returns its app and action.
std::pair<CLI::App*, Action> add_audit_lemmas(CLI::App* audit);
std::pair<CLI::App*, Action> add_audit_solver(CLI::App* audit);
std::pair<CLI::App*, Action> add_audit_crosscheck(CLI::App* audit);
std::pair<CLI::App*, Action> add_audit_claim(CLI::App* audit);
std::pair<CLI::App*, Action> add_audit_generator(CLI::App* audit);

}  // namespace hocbs::cli
