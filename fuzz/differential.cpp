// Fuzz harness, differential: bytes -> a tiny instance (grid up to 5x5 with obstacles,
// 1-4 agents, distinct starts and distinct goals) -> every safe variant of
// variant_names() (and, with a flag, their "!full-id" forms) under a node limit, and
// the validator's exact oracle. Properties:
//  * an optimal answer has the oracle's SOC, a plan the independent validator accepts
//    with the reported SOC and makespan, and lower bound == SOC;
//  * "infeasible" only when the oracle proves it; no plan when the oracle proves
//    infeasibility; a node limit or timeout is no verdict, but its lower bound is at
//    most the optimum (and at least the sum of single-agent distances);
//  * the exact feasibility test agrees with the oracle (with and without rotations);
//  * all variants that answer agree with each other (also when the oracle gives up);
//  * the solver's plan written by src/io/plan_writers in each format is read back by
//    the validator's readers (format detected from the content) as the same motion,
//    and still valid with the claims the file makes;
//  * with a flag, one variant run twice gives the same plan and counts (determinism).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <mapfv/check.hpp>
#include <mapfv/input_error.hpp>
#include <mapfv/oracle.hpp>
#include <mapfv/plan.hpp>

#include "audit/validation.hpp"
#include "cbs/search.hpp"
#include "core/distance_table.hpp"
#include "core/feasibility.hpp"
#include "ct/solver_config.hpp"
#include "fuzz_support.hpp"
#include "io/movingai.hpp"
#include "io/plan_writers.hpp"

namespace {

using namespace hocbs;

// The instance as a .map + .scen pair, for the failure message (docs/formats.md: every
// interesting instance can be written out for any MAPF tool).
std::string show(const Instance& inst) {
    std::ostringstream out;
    out << "--- fuzz.map ---\n";
    write_map(out, inst.grid);
    out << "--- fuzz.scen ---\n";
    write_scen(out, inst, "fuzz.map");
    return out.str();
}

Instance instance_from(fuzz::Bytes& bytes) {
    int w = bytes.in_range(1, 5), h = bytes.in_range(1, 5);
    if (w * h < 2) h = 2;
    const int pct = bytes.in_range(0, 45);
    std::vector<bool> blocked(static_cast<std::size_t>(w * h));
    for (std::size_t c = 0; c < blocked.size(); ++c) blocked[c] = bytes.in_range(0, 99) < pct;
    blocked.front() = false;  // at least two free cells
    blocked.back() = false;
    Instance inst;
    inst.grid = Grid(w, h, blocked);
    std::vector<Cell> free = inst.grid.free_cells();
    const int wanted = bytes.in_range(1, 4);
    int k = 1;  // the oracle's joint state space (free + 1)^k stays small
    while (k < wanted && k + 1 <= static_cast<int>(free.size()) &&
           std::pow(free.size() + 1.0, k + 1) <= 2.0e5)
        ++k;
    std::vector<Cell> pool_s = free, pool_g = free;
    for (int i = 0; i < k; ++i) {
        const std::size_t s = static_cast<std::size_t>(bytes.in_range(0, 255)) % pool_s.size();
        const std::size_t g = static_cast<std::size_t>(bytes.in_range(0, 255)) % pool_g.size();
        inst.starts.push_back(pool_s[s]);
        inst.goals.push_back(pool_g[g]);
        pool_s.erase(pool_s.begin() + static_cast<std::ptrdiff_t>(s));
        pool_g.erase(pool_g.begin() + static_cast<std::ptrdiff_t>(g));
    }
    return inst;
}

// Writes the result with hocbs's writer in `format`, reads it with the validator's
// reader (auto-detected) and checks the motion and validity.
void check_written_plan(const Instance& inst, const Result& r, PlanFormat format,
                        const std::string& ctx) {
    std::ostringstream out;
    write_plan(out, format, r, inst);
    const std::string text = out.str();
    const mapfv::Instance minst = to_mapfv(inst);
    mapfv::ReadOptions ro;
    ro.starts = minst.starts;
    // A Tracker plan where nobody moves is blank: detection cannot tell (say the format).
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        ro.format = mapfv::PlanFormat::tracker;
    mapfv::Plan read;
    try {
        read = mapfv::parse_plan(text, "written", ro);
    } catch (const mapfv::InputError& e) {
        FUZZ_CHECK(false, std::string("the validator cannot read hocbs's plan: ") + e.what() +
                              "\n--- written ---\n" + text + ctx);
    }
    const mapfv::Plan expected = to_mapfv(r.plan, inst.grid);
    FUZZ_CHECK(
        mapfv::same_motion(read.paths, expected.paths),
        "hocbs's plan writer and the validator's reader disagree on the motion\n--- written ---\n" +
            text + ctx);
    const mapfv::Report report = mapfv::check_plan(minst, read);
    FUZZ_CHECK(report.valid(), "the written plan is rejected: " + first_violation(report) +
                                   "\n--- written ---\n" + text + ctx);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Bytes bytes(data, size);
    const std::uint8_t flags = bytes.byte();
    const Instance inst = instance_from(bytes);
    FUZZ_CHECK(inst.structural_problem().empty(), inst.structural_problem());
    const std::string ctx = "\n" + show(inst);

    static const bool verbose = std::getenv("HOCBS_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "%s", ctx.c_str());
    mapfv::OracleOptions oo;
    oo.max_expansions = 300'000;
    const mapfv::OracleResult oracle = mapfv::solve_optimal(to_mapfv(inst), oo);
    if (verbose)
        std::fprintf(stderr, "oracle: %s soc %lld, %llu expanded\n",
                     mapfv::to_string(oracle.status).c_str(), static_cast<long long>(oracle.soc),
                     static_cast<unsigned long long>(oracle.expanded));
    const bool known = oracle.status == mapfv::OracleStatus::optimal;
    const bool infeasible = oracle.status == mapfv::OracleStatus::infeasible;
    if (known) {
        mapfv::Plan op = oracle.plan;
        const mapfv::Report rep = mapfv::check_plan(to_mapfv(inst), op);
        FUZZ_CHECK(rep.valid() && rep.soc == oracle.soc,
                   "the oracle's own plan is rejected: " + first_violation(rep) + ctx);
    }

    const DistanceTable dist(inst);
    const bool reachable = dist.first_unreachable_agent() < 0;
    FUZZ_CHECK(reachable || !known, "the oracle solved an instance with an unreachable goal" + ctx);
    // The exact feasibility test agrees with the oracle both ways, in both motion models.
    if (known || infeasible) {
        const FeasibilityVerdict v = decide_feasibility(inst);
        FUZZ_CHECK(v.feasible == known,
                   std::string("the feasibility test says ") +
                       (v.feasible ? "feasible" : "infeasible (" + v.reason + ")") +
                       ", the oracle the opposite" + ctx);
        mapfv::OracleOptions strict = oo;
        strict.allow_rotations = false;
        const mapfv::OracleResult no_rot = mapfv::solve_optimal(to_mapfv(inst), strict);
        if (no_rot.status == mapfv::OracleStatus::optimal ||
            no_rot.status == mapfv::OracleStatus::infeasible) {
            const FeasibilityVerdict w = decide_feasibility(inst, MotionModel::kNoRotations);
            FUZZ_CHECK(w.feasible == (no_rot.status == mapfv::OracleStatus::optimal),
                       "the feasibility test without rotations disagrees with the oracle" + ctx);
        }
    }

    std::vector<std::string> variants = variant_names();
    if (flags & 1)
        for (const std::string& n : variant_names())
            if (config_from_name(n)->head_on) variants.push_back(n + "!full-id");

    std::optional<long long> answer;  // the SOC every answering variant must give
    std::string answered_by;
    std::optional<std::string> infeasible_by;
    std::vector<std::pair<std::string, long long>> bounds;  // lower bounds of unfinished runs
    bool wrote = false;
    for (const std::string& v : variants) {
        const std::optional<SolverConfig> config = config_from_name(v);
        FUZZ_CHECK(config && !config->is_unsafe() && config->name() == v,
                   "variant table entry " + v + " does not round-trip through its name");
        Limits limits;
        // Small limits keep an execution short (under ASan, WDG's pair searches make a
        // CT node ~50x dearer); the oracle proves infeasibility, CBS cannot: stop early.
        limits.time_s = 2;
        limits.node_limit = infeasible ? 20 : config->prioritize_conflicts ? 300 : 120;
        const Result r = solve(inst, *config, limits);
        const std::string who = v + ": " + to_string(r.status);
        if (verbose)
            std::fprintf(stderr, "%s soc %lld lb %lld in %.3f s, %lld CT nodes\n", who.c_str(),
                         r.soc, r.lower_bound, r.runtime_s,
                         static_cast<long long>(r.stats.ct_expanded));
        FUZZ_CHECK(r.solver == v, who + " reports solver " + r.solver);
        switch (r.status) {
            case SolveStatus::kOptimal: {
                FUZZ_CHECK(!infeasible,
                           who + " returned a plan, the oracle proves infeasibility" + ctx);
                FUZZ_CHECK(!known || r.soc == oracle.soc, who + " soc " + std::to_string(r.soc) +
                                                              " != optimal " +
                                                              std::to_string(oracle.soc) + ctx);
                FUZZ_CHECK(!answer || *answer == r.soc, who + " soc " + std::to_string(r.soc) +
                                                            " but " + answered_by + " gave " +
                                                            std::to_string(*answer) + ctx);
                FUZZ_CHECK(!infeasible_by, who + " solved it, " + infeasible_by.value_or("") +
                                               " said infeasible" + ctx);
                FUZZ_CHECK(r.lower_bound == r.soc, who + " lower bound != soc" + ctx);
                FUZZ_CHECK(static_cast<int>(r.plan.size()) == inst.num_agents(),
                           who + " plan size");
                const mapfv::Report report = validate_result(inst, r);
                FUZZ_CHECK(report.valid(),
                           who + " plan rejected: " + first_violation(report) + ctx);
                answer = r.soc;
                answered_by = v;
                if (!wrote) {
                    for (PlanFormat f : {PlanFormat::kJson, PlanFormat::kLacam, PlanFormat::kCbsh,
                                         PlanFormat::kTracker})
                        check_written_plan(inst, r, f, ctx);
                    wrote = true;
                }
                break;
            }
            case SolveStatus::kInfeasible:
                FUZZ_CHECK(!known,
                           who + " but the oracle finds soc " + std::to_string(oracle.soc) + ctx);
                FUZZ_CHECK(!answer, who + " but " + answered_by + " solved it" + ctx);
                FUZZ_CHECK(r.plan.empty(), who + " with a plan");
                infeasible_by = v;
                break;
            case SolveStatus::kNodeLimit:
            case SolveStatus::kTimeout:
            case SolveStatus::kMemoryLimit:
                FUZZ_CHECK(!known || r.lower_bound <= oracle.soc,
                           who + " lower bound " + std::to_string(r.lower_bound) + " > optimal " +
                               std::to_string(oracle.soc) + ctx);
                FUZZ_CHECK(!reachable || r.lower_bound >= dist.sum_of_distances(),
                           who + " lower bound " + std::to_string(r.lower_bound) +
                               " below the sum of distances " +
                               std::to_string(dist.sum_of_distances()) + ctx);
                bounds.emplace_back(v, r.lower_bound);
                break;
        }
    }
    for (const auto& [v, lb] : bounds)
        FUZZ_CHECK(!answer || lb <= *answer, v + " lower bound " + std::to_string(lb) + " > " +
                                                 answered_by + "'s optimum " +
                                                 std::to_string(*answer) + ctx);

    if (flags & 2) {  // determinism of one variant
        const std::string& v = variants[bytes.in_range(0, 255) % variants.size()];
        Limits limits;
        limits.time_s = 1e6;  // only runs the clock does not cut are promised to repeat
        limits.node_limit = 100;
        limits.seed = bytes.in_range(0, 3);
        const Result a = solve(inst, *config_from_name(v), limits);
        const Result b = solve(inst, *config_from_name(v), limits);
        FUZZ_CHECK(a.status == b.status && a.plan == b.plan && a.soc == b.soc &&
                       a.lower_bound == b.lower_bound &&
                       a.stats.ct_expanded == b.stats.ct_expanded &&
                       a.stats.ct_generated == b.stats.ct_generated &&
                       a.stats.ll_expanded == b.stats.ll_expanded,
                   v + " is not deterministic (seed " + std::to_string(limits.seed) + ")" + ctx);
    }
    return 0;
}
