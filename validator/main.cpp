// mapf-validate: checks a MAPF plan against a MovingAI instance; the only place of
// mapfv that prints or chooses exit codes (0 valid, 1 invalid or, with --optimal, not
// optimal, 2 unreadable input, 3 --optimal undecided).
#include <CLI/CLI.hpp>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "mapfv/mapfv.hpp"
#include "whole_number_option.hpp"

namespace {

// kInvalid is also the code of a valid plan that --optimal finds not optimal.
enum Exit { kValid = 0, kInvalid = 1, kBadInput = 2, kUndecided = 3 };

struct Args {
    std::string map, scen, plan;
    std::optional<std::size_t> k;
    std::string format = "auto";
    bool flip_up_down = false;
    std::string blocked = "@OTW";
    std::optional<std::int64_t> claimed_soc, claimed_makespan;
    bool forbid_following = false, forbid_rotations = false;
    bool ignore_plan_claims = false;
    bool all = false, json = false, optimal = false, timing = false;
    std::uint64_t oracle_max_states = mapfv::OracleOptions{}.max_joint_states;
    std::uint64_t oracle_max_expansions = mapfv::OracleOptions{}.max_expansions;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const Args& args) {
    using namespace mapfv;
    const auto t0 = std::chrono::steady_clock::now();
    MapOptions map_options;
    map_options.blocked = args.blocked;
    const Instance instance = read_instance(args.map, args.scen, args.k, map_options);
    ReadOptions read;
    read.format = *plan_format_from_string(args.format);
    read.flip_up_down = args.flip_up_down;
    read.starts = instance.starts;
    const Plan plan = read_plan(args.plan, read);
    const double read_s = seconds_since(t0);

    const auto t1 = std::chrono::steady_clock::now();
    CheckOptions check;
    check.allow_following = !args.forbid_following;
    check.allow_rotations = !args.forbid_rotations;
    check.claimed_soc = args.claimed_soc;
    check.claimed_makespan = args.claimed_makespan;
    check.check_plan_claims = !args.ignore_plan_claims;
    check.max_violations = args.all ? 0 : 1;
    Report report = check_plan(instance, plan, check);
    const double check_s = seconds_since(t1);
    if (args.timing)
        std::fprintf(stderr,
                     "timing: read %.3f s, check %.3f s, %llu agent-steps, %.0f steps/s checked\n",
                     read_s, check_s, static_cast<unsigned long long>(report.steps),
                     check_s > 0 ? static_cast<double>(report.steps) / check_s : 0.0);

    std::optional<OracleResult> oracle;
    if (args.optimal) {
        if (report.valid()) {
            OracleOptions o;
            o.allow_following = check.allow_following;
            o.allow_rotations = check.allow_rotations;
            o.max_joint_states = args.oracle_max_states;
            o.max_expansions = args.oracle_max_expansions;
            oracle = solve_optimal(instance, o);
            check_optimality(report, *oracle);
        } else {
            report.notes.push_back("--optimal: the oracle was not run because the plan is invalid");
        }
    }
    const bool undecided = oracle && (oracle->status == OracleStatus::too_large ||
                                      oracle->status == OracleStatus::limit_reached);

    if (args.json) {
        std::cout << report_to_json(report) << "\n";
    } else {
        for (const Violation& v : report.violations) std::cout << v.message << "\n";
        for (const std::string& n : report.notes) std::cout << "note: " << n << "\n";
        if (report.valid()) {
            std::cout << "valid: " << report.num_agents << " agents, soc " << *report.soc
                      << ", makespan " << *report.makespan << " (" << report.steps
                      << " agent-steps, " << to_string(plan.format) << " format)";
            if (report.optimal_soc) std::cout << ", optimal soc " << *report.optimal_soc;
            std::cout << "\n";
        } else if (report.plan_valid()) {
            std::cout << "valid but not optimal: soc " << *report.soc << ", the optimum is "
                      << *report.optimal_soc << " (" << report.num_agents << " agents, makespan "
                      << *report.makespan << ", " << report.steps << " agent-steps, "
                      << to_string(plan.format) << " format)\n";
        } else {
            std::cout << "invalid: ";
            if (report.truncated && !args.all)
                std::cout << "stopped at the first violation (--all lists all)\n";
            else
                std::cout << report.violations.size()
                          << (report.violations.size() == 1 ? " violation\n" : " violations\n");
        }
    }
    if (undecided) {
        std::cerr << "mapf-validate: --optimal: " << oracle->message << "\n";
        return report.valid() ? kUndecided : kInvalid;
    }
    return report.valid() ? kValid : kInvalid;
}

}  // namespace

int main(int argc, char** argv) {
    Args args;
    CLI::App app{
        "mapf-validate: check a MAPF plan (hocbs JSON, lacam/pibt2, CBSH2-RTC/EECBS paths or "
        "MAPF Tracker action strings) against a MovingAI map and scenario.\n"
        "Exit codes: 0 valid, 1 invalid plan or wrong claimed cost (with --optimal: or "
        "valid but not optimal), 2 unreadable input, 3 --optimal could not decide (instance "
        "too large or limit reached).\n"
        "agent-steps (in the verdict and --timing): the sum over agents of the time at which "
        "each reaches its last cell for good, the same in every plan format (the SOC when "
        "every agent ends at its goal)."};
    app.add_option("-m,--map", args.map, "MovingAI .map file")->required();
    app.add_option("-a,--scen", args.scen, "MovingAI .scen file (the first k rows are the agents)")
        ->required();
    app.add_option("-k,--agents", args.k, "number of agents (default: every row of the scenario)")
        ->check(mapfv::cli::whole_in(1, 10'000'000, "agents"));
    app.add_option("plan", args.plan, "the plan file")->required();
    app.add_option("--format", args.format, "plan format (default: detected from the content)")
        ->check(CLI::IsMember({"auto", "json", "lacam", "cbsh", "tracker"}));
    app.add_flag("--flip-up-down", args.flip_up_down,
                 "MAPF Tracker: 'u' is y+1 and 'd' is y-1 (the documented convention is the "
                 "opposite)");
    app.add_option("--blocked", args.blocked,
                   "blocked map characters (default @OTW; @T for MAPF Tracker/lacam, @OTWGS "
                   "for CBSH2-RTC/EECBS; a cbsh plan on a map with other characters than '.' "
                   "free gets a note)")
        ->check([](const std::string& s) -> std::string {
            if (s.empty()) return "give at least one character";
            for (char c : s)
                if (std::string("@OTWGS").find(c) == std::string::npos)
                    return std::string("'") + c + "' is not among @OTWGS";
            return "";
        });
    app.add_option("--claimed-soc", args.claimed_soc, "the SOC the plan should have")
        ->check(mapfv::cli::whole_in(0, std::uint64_t{1} << 62, "time steps"));
    app.add_option("--claimed-makespan", args.claimed_makespan, "the makespan the plan should have")
        ->check(mapfv::cli::whole_in(0, std::uint64_t{1} << 62, "time steps"));
    app.add_flag("--forbid-following", args.forbid_following,
                 "report `following`: an agent entering a cell another one leaves in the same "
                 "step (implies --forbid-rotations)");
    app.add_flag("--forbid-rotations", args.forbid_rotations,
                 "report `rotation`: 3+ agents moving along a cycle in one step");
    app.add_flag("--ignore-plan-claims", args.ignore_plan_claims,
                 "do not compare the soc/makespan written in the plan file");
    app.add_flag("--all", args.all, "report every violation, not just the first");
    app.add_flag("--json", args.json, "print a machine-readable JSON report");
    app.add_flag("--optimal", args.optimal,
                 "also check that the plan's SOC is optimal, with the exact oracle (tiny "
                 "instances only)");
    app.add_option("--oracle-max-states", args.oracle_max_states,
                   "refuse --optimal when (passable cells + 1)^agents exceeds this")
        ->check(mapfv::cli::whole_in(1, std::uint64_t{1} << 40, "joint states"))
        ->capture_default_str();
    app.add_option("--oracle-max-expansions", args.oracle_max_expansions,
                   "give up --optimal after this many expanded joint states")
        ->check(mapfv::cli::whole_in(1, std::uint64_t{1} << 40, "joint states"))
        ->capture_default_str();
    app.add_flag("--timing", args.timing,
                 "print read and check times, and agent-steps per second, to stderr");
    // One line per argument error, like every other error.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return "mapf-validate: " + std::string(e.what()) + " (see --help)\n";
    });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : kBadInput;
    }
    try {
        return run(args);
    } catch (const mapfv::InputError& e) {
        std::cerr << e.what() << "\n";
        return kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "mapf-validate: " << e.what() << "\n";
        return kBadInput;
    }
}
