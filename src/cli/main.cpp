// hocbs: the command-line program. Dispatches to one subcommand and maps outcomes to
// exit codes (2 for bad input, with a one-line "file:line: message" on stderr).
#include <malloc.h>

#include <iostream>
#include <vector>

#include "cli/commands.hpp"
#include "io/input_error.hpp"
#include "process/child_processes.hpp"

int main(int argc, char** argv) {
    // Children (bench runs, audited solvers, gnuplot) stop when hocbs is stopped.
    hocbs::children::stop_with_parent();
    // A search frees and reallocates MDDs, paths and CT nodes all the time: glibc's
    // default returns the heap's top to the kernel at 128 KB free and faults it back in
    // (a tenth of the run on maze-32-32-2 random-4 k=20, docs/RESULTS.md). Up to 64 MB
    // stay mapped; the peak resident memory is not raised by it.
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    CLI::App app{"hocbs: optimal multi-agent path finding with CBS and the head-on technique"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "hocbs 0.1.0");
    // One line per argument error, like every other error (docs/input.md).
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return "hocbs: " + std::string(e.what()) + " (see --help)\n";
    });
    std::vector<std::pair<CLI::App*, hocbs::cli::Action>> actions;
    auto remember = [&](hocbs::cli::Action action) {
        actions.emplace_back(app.get_subcommands({}).back(), std::move(action));
    };
    remember(hocbs::cli::add_info(app));
    remember(hocbs::cli::add_solve(app));
    remember(hocbs::cli::add_gen(app));
    remember(hocbs::cli::add_bench(app));
    remember(hocbs::cli::add_audit(app));
    remember(hocbs::cli::add_render(app));
    remember(hocbs::cli::add_convert(app));
    remember(hocbs::cli::add_lint(app));

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : hocbs::cli::kExitBadInput;
    }
    try {
        for (auto& [sub, action] : actions) {
            if (sub->parsed()) return action();
        }
    } catch (const hocbs::InputError& e) {
        std::cerr << "hocbs: " << e.what() << '\n';
        return hocbs::cli::kExitBadInput;
    } catch (const std::bad_alloc&) {
        std::cerr << "hocbs: out of memory\n";
        return hocbs::cli::kExitLimit;
    }
    return hocbs::cli::kExitBadInput;
}
