// `hocbs audit ...`: the project's checks as a tool, one subcommand per file:
// `audit lemmas` (cli/audit_lemmas.cpp) checks split rules given as data; `audit solver`
// (cli/audit_solver.cpp) property-tests an external solver by its command line;
// `audit crosscheck` (cli/audit_crosscheck.cpp) runs the hocbs variants against the
// oracle; `audit claim` (cli/audit_claim.cpp) audits one optimality claim; `audit
// generator` (cli/audit_generator.cpp) fuzzes an instance generator.
#include "cli/commands.hpp"

namespace hocbs::cli {

Action add_audit(CLI::App& app) {
    CLI::App* audit =
        app.add_subcommand("audit", "Audit split rules, solvers and optimality claims");
    audit->require_subcommand(1);
    const std::vector<std::pair<CLI::App*, Action>> subcommands = {
        add_audit_lemmas(audit), add_audit_solver(audit), add_audit_crosscheck(audit),
        add_audit_claim(audit), add_audit_generator(audit)};
    return [subcommands]() -> int {
        for (const auto& [sub, run] : subcommands)
            if (sub->parsed()) return run();
        return kExitBadInput;
    };
}

}  // namespace hocbs::cli
