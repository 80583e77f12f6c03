// mapf-certify: checks a hocbs certificate (docs/certificates.md) against a MovingAI
// instance; the only place of mapfv's certificate checker that prints or chooses exit
// codes (0 verified, 1 rejected, 2 unreadable input).
#include <CLI/CLI.hpp>
#include <charconv>
#include <chrono>
#include <iostream>
#include <string>
#include <string_view>

#include "mapfv/certify.hpp"
#include "mapfv/input_error.hpp"
#include "whole_number_option.hpp"

namespace {

enum Exit { kVerified = 0, kRejected = 1, kBadInput = 2 };

struct Args {
    std::string map, scen, certificate;
    std::size_t k = 0;
    bool json = false, stats = false;
    std::string blocked;
    mapfv::cert::CertifyOptions options;
};

void print_stats(std::ostream& out, const mapfv::cert::CertifyStats& s, double seconds) {
    out << "stats: " << s.trees << " trees, " << s.nodes << " nodes (" << s.frontier
        << " frontier), " << s.cost_searches << " cost searches, " << s.memo_hits << " memo hits, "
        << s.witness_reuses << " costs kept by their paths, " << s.arrival_searches
        << " earliest-arrival searches, " << s.bfs << " BFS, " << s.mdds << " MDDs, "
        << s.pair_tests << " pair tests (" << s.pair_memo_hits << " memoised), " << s.covers
        << " vertex covers (" << s.inexact_covers << " bounded, " << s.cover_work << " work), "
        << s.work << " work units, " << seconds << " s\n";
}

}  // namespace

int main(int argc, char** argv) {
    Args args;
    CLI::App app{
        "mapf-certify: check a hocbs certificate (docs/certificates.md): a constraint tree that "
        "proves the "
        "optimal sum of costs of a MovingAI instance, or a lower bound on it.\n"
        "Prints 'verified: optimal SOC N', 'verified: SOC >= L' or 'rejected: <the first flaw>'.\n"
        "Exit codes: 0 verified, 1 rejected, 2 unreadable input."};
    app.add_option("-m,--map", args.map, "MovingAI .map file")->required();
    app.add_option("-a,--scen", args.scen, "MovingAI .scen file (the first k rows are the agents)")
        ->required();
    app.add_option("-k,--agents", args.k, "number of agents")
        ->required()
        ->check(mapfv::cli::whole_in(1, 10'000'000, "agents"));
    app.add_option("certificate", args.certificate, "the certificate (JSON Lines)")->required();
    app.add_flag("--json", args.json, "print the verdict as one JSON object");
    app.add_flag("--stats", args.stats, "also print what the check computed, and its time");
    app.add_option(
           "--blocked", args.blocked,
           "require the certificate's blocked map characters to be exactly these (e.g. @OTW)")
        ->check([](const std::string& s) -> std::string {
            for (char c : s)
                if (std::string("@OTWGS").find(c) == std::string::npos)
                    return std::string("'") + c + "' is not among @OTWGS";
            return "";
        });
    app.add_option("--max-time", args.options.max_time,
                   "refuse certificates whose constraints name later times")
        ->check(mapfv::cli::whole_in(1, std::uint64_t{1} << 30, "time steps"))
        ->capture_default_str();
    app.add_option("--max-work", args.options.max_work,
                   "refuse certificates needing more work units in total")
        ->check(mapfv::cli::whole_in(1, std::uint64_t{1} << 50, "work units"))
        ->capture_default_str();
    app.add_option("--max-search-work", args.options.max_work_per_search,
                   "refuse certificates needing more work units for one search, MDD or pair test")
        ->check(mapfv::cli::whole_in(1, std::uint64_t{1} << 50, "work units"))
        ->capture_default_str();
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return "mapf-certify: " + std::string(e.what()) + " (see --help)\n";
    });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : kBadInput;
    }
    if (!args.blocked.empty()) args.options.blocked = args.blocked;
    try {
        const auto t0 = std::chrono::steady_clock::now();
        const mapfv::cert::CertifyResult r =
            mapfv::cert::certify_files(args.certificate, args.map, args.scen, args.k, args.options);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (args.json) {
            std::cout << mapfv::cert::result_to_json(r) << "\n";
        } else {
            std::cout << r.summary() << "\n";
            if (args.stats) print_stats(std::cout, r.stats, seconds);
        }
        return r.verified() ? kVerified : kRejected;
    } catch (const mapfv::InputError& e) {
        std::cerr << e.what() << "\n";
        return kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "mapf-certify: " << e.what() << "\n";
        return kBadInput;
    }
}
