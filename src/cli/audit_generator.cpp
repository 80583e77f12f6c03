// `hocbs audit generator --cmd 'TEMPLATE' --seeds A..B [...]`: fuzzes a user's instance
// generator (audit/generator_audit.hpp). Exit 0 all seeds clean, 1 a defect, 3 only
// timeouts, 2 bad arguments.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "audit/generator_audit.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"

namespace hocbs::cli {

namespace {

namespace fs = std::filesystem;

struct GeneratorCliOptions {
    std::string cmd, seeds = "1..10", expect = "any", keep, size, obstacles;
    int agents = 0, expect_agents = 0;
    double timeout_s = 10;
    std::string blocked = "@OTW";
    bool json = false, quiet = false;
};

// "A..B" with 0 <= A <= B < 2^63 and at most 10^6 seeds.
bool parse_seeds(const std::string& text, std::uint64_t& a, std::uint64_t& b) {
    const auto dots = text.find("..");
    if (dots == std::string::npos) return false;
    const std::string lo = text.substr(0, dots), hi = text.substr(dots + 2);
    if (!check_whole(lo, seed_range()).empty() || !check_whole(hi, seed_range()).empty())
        return false;
    a = std::stoull(lo);
    b = std::stoull(hi);
    return a <= b && b - a < 1'000'000;
}

int run(const GeneratorCliOptions& opt) {
    audit::GeneratorAuditOptions o;
    o.command_template = opt.cmd;
    if (!parse_seeds(opt.seeds, o.first_seed, o.last_seed))
        return bad_input(
            "--seeds: expected A..B, whole numbers with A <= B and at most 1000000 seeds, got '" +
            opt.seeds + "'");
    o.agents = opt.agents;
    o.timeout_s = opt.timeout_s;
    o.blocked = opt.blocked;
    if (opt.expect == "solvable")
        o.expect.solvable = true;
    else if (opt.expect != "any")
        return bad_input("--expect: expected solvable or any, got '" + opt.expect + "'");
    if (!opt.size.empty()) {
        const auto x = opt.size.find('x');
        const std::string w = x == std::string::npos ? "" : opt.size.substr(0, x);
        const std::string h = x == std::string::npos ? "" : opt.size.substr(x + 1);
        const WholeRange side{1, 65536, "cells"};
        if (x == std::string::npos || !check_whole(w, side).empty() ||
            !check_whole(h, side).empty())
            return bad_input("--expect-size: expected WxH with 1 <= W, H <= 65536, got '" +
                             opt.size + "'");
        o.expect.size = {std::stoi(w), std::stoi(h)};
    }
    if (opt.expect_agents > 0) o.expect.agents = opt.expect_agents;
    if (!opt.obstacles.empty()) {
        const auto colon = opt.obstacles.find(':');
        const std::string r = opt.obstacles.substr(0, colon);
        const RealRange ratio{0, 1, false, "", false};
        if (!check_real(r, ratio).empty() ||
            (colon != std::string::npos &&
             !check_real(opt.obstacles.substr(colon + 1), ratio).empty()))
            return bad_input(
                "--expect-obstacles: expected R or R:TOLERANCE, numbers from 0 to 1, got '" +
                opt.obstacles + "'");
        o.expect.obstacles = std::stod(r);
        if (colon != std::string::npos)
            o.expect.obstacle_tolerance = std::stod(opt.obstacles.substr(colon + 1));
    }
    try {
        audit::check_generator_template(o.command_template, o.agents);
    } catch (const std::invalid_argument& e) {
        return bad_input(std::string("--cmd: ") + e.what());
    }
    if (!opt.keep.empty()) o.keep_dir = opt.keep;
    std::string pattern = (fs::temp_directory_path() / "hocbs-genaudit-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
        return bad_input(pattern + ": cannot create a work directory");
    o.work_dir = pattern;
    struct Cleanup {
        fs::path dir;
        ~Cleanup() {
            std::error_code ec;
            fs::remove_all(dir, ec);
        }
    } cleanup{o.work_dir};
    const bool tty = ::isatty(2) != 0;
    if (!opt.quiet)
        o.on_progress = [tty](std::uint64_t seed, std::size_t done, std::size_t total) {
            if (tty)
                std::cerr << "\r" << done << "/" << total << " seeds (seed " << seed << ")\033[K"
                          << std::flush;
        };
    const audit::GeneratorAuditReport r = audit::audit_generator(o);
    if (!opt.quiet && tty) std::cerr << "\r\033[K" << std::flush;
    const bool defects = r.defective > 0;
    if (opt.json) {
        nlohmann::ordered_json j;
        j["result"] = defects ? "defects" : r.timeouts > 0 ? "timeouts" : "clean";
        j["seeds"] = r.seeds.size();
        j["clean"] = r.clean;
        j["timeouts"] = r.timeouts;
        j["defective"] = r.defective;
        j["elapsed_s"] = r.elapsed_s;
        nlohmann::ordered_json classes = nlohmann::ordered_json::object();
        for (const auto& [cls, n] : r.defect_count)
            classes[cls] = {{"seeds", n}, {"first_seed", r.first_seed.at(cls)}};
        j["defects"] = std::move(classes);
        nlohmann::ordered_json per = nlohmann::ordered_json::array();
        for (const audit::SeedResult& s : r.seeds) {
            nlohmann::ordered_json e = {{"seed", s.seed},
                                        {"outcome", !s.defects.empty() ? "defective"
                                                    : s.timed_out      ? "timeout"
                                                                       : "clean"},
                                        {"defects", s.detail},
                                        {"runtime_s", s.runtime_s}};
            if (!s.kept.empty()) e["kept"] = s.kept;
            per.push_back(std::move(e));
        }
        j["per_seed"] = std::move(per);
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << (defects          ? "DEFECTS"
                      : r.timeouts > 0 ? "TIMEOUTS"
                                       : "CLEAN")
                  << ": " << r.seeds.size() << " seeds: " << r.clean << " clean, " << r.defective
                  << " with defects, " << r.timeouts << " timeouts (" << r.elapsed_s << " s)\n";
        for (const auto& [cls, n] : r.defect_count) {
            const std::uint64_t first = r.first_seed.at(cls);
            std::string detail;
            for (const audit::SeedResult& s : r.seeds)
                if (s.seed == first) detail = s.detail.at(cls);
            std::cout << "  " << cls << ": " << n << " seed" << (n == 1 ? "" : "s")
                      << ", first seed " << first << ": " << detail << '\n';
        }
        if (defects && opt.keep.empty())
            std::cout << "(use --keep DIR to keep the failing instances)\n";
        if (defects && !opt.keep.empty())
            std::cout << "kept the failing instances in " << opt.keep << '\n';
    }
    if (defects) return kExitFailure;
    if (r.timeouts > 0) return kExitLimit;
    return kExitOk;
}

}  // namespace

std::pair<CLI::App*, Action> add_audit_generator(CLI::App* audit) {
    auto opt = std::make_shared<GeneratorCliOptions>();
    CLI::App* sub = audit->add_subcommand(
        "generator", "Fuzz an instance generator: clean, deterministic, solvable instances?");
    sub->add_option("--cmd", opt->cmd,
                    "Shell command template with {seed} {map} {scen} and {k} (with --agents); it "
                    "must write the "
                    "instance to {map} and {scen}")
        ->required();
    sub->add_option("--seeds", opt->seeds, "Seeds A..B")->capture_default_str();
    add_whole(sub, "--agents", opt->agents, "The number of agents passed as {k} (and linted)",
              agents_range());
    sub->add_option("--expect", opt->expect, "solvable (every instance has a plan) or any")
        ->capture_default_str();
    sub->add_option("--expect-size", opt->size, "Every map is WxH");
    add_whole(sub, "--expect-agents", opt->expect_agents, "Every scenario has exactly K agent rows",
              agents_range());
    sub->add_option("--expect-obstacles", opt->obstacles,
                    "Obstacle ratio R, or R:TOLERANCE (default tolerance 0.01)");
    add_real(sub, "--timeout-per-run", opt->timeout_s, "Seconds per run of the generator",
             seconds_range())
        ->capture_default_str();
    sub->add_option("--keep", opt->keep,
                    "Keep the failing instances (and what failed) in this folder");
    sub->add_option("--blocked", opt->blocked, "Map characters that are obstacles")
        ->capture_default_str();
    sub->add_flag("--json", opt->json, "Machine-readable report with per-seed results");
    sub->add_flag("-q,--quiet", opt->quiet, "No progress line");
    return {sub, [opt] { return run(*opt); }};
}

}  // namespace hocbs::cli
