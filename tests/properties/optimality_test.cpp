// Properties 1, 2, 6 and 7 of the audit: every variant in the table returns the exact
// oracle's optimal SOC, or no plan exactly when the oracle proves the instance
// infeasible (completeness on tiny instances, with a node limit large enough to
// matter); every returned plan passes the independent validator with the reported
// SOC and makespan; runs are deterministic; and the unsafe reproductions are caught.
#include <map>
#include <memory>

#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "audit/validation.hpp"
#include "cbs/search.hpp"
#include "properties/tiny.hpp"

using namespace hocbs;

namespace {

// Every variant of the table, plus the full head-on identification on the two
// variants that differ most (with and without a heuristic), and bypass switched; that the
// acceleration gives the same classes everywhere is its own property (theorem1_test.cpp).
std::vector<std::string> variants_under_test() {
    std::vector<std::string> names = variant_names();
    names.push_back("ICBS+h!full-id");
    names.push_back("WDG+h!full-id");
    // Without bypass (on in the whole ICBS family), and with it on plain CBS.
    names.push_back("WDG+hrct!no-bp");
    names.push_back("CBS!bp");
    // Rectangles entering after the start (the entrance-guarded split).
    names.push_back("WDG+hrct!rect-late");
    // Cardinal rectangles only (semi- and non-cardinal ones are used by default).
    names.push_back("WDG+hrct!rect-cardinal");
    // Ties and bypasses by the number of conflicts instead of conflicting pairs.
    names.push_back("WDG+hrct!count-conflicts");
    names.push_back("ICBS!count-conflicts");
    // WDG whose pair sub-searches stop after one node: edge weights from cut-short
    // searches, inherited down the tree.
    names.push_back("WDG+hrct!pair-nodes=1");
    // The open list with one order only (both orders are interleaved by default).
    names.push_back("WDG+hrct!one-order");
    names.push_back("ICBS!one-order");
    // Conflicts of equal class by the earliest first (a hashed order by default).
    names.push_back("WDG+hrct!earliest");
    names.push_back("ICBS+h!earliest");
    // Corridor reasoning without pseudo-corridors (on by default with "+c").
    names.push_back("WDG+hrct!no-pseudo");
    // The paper's conflict order (head-on first) with corridor and target reasoning.
    names.push_back("WDG+hrct!headon-first");
    // Generalised rectangles (the default), also with ICBS and with CG (which runs the
    // GR reasoning at classification rather than deferring it: cbs/classify.hpp).
    names.push_back("WDG+hrct!gr");
    names.push_back("ICBS+r!gr");
    names.push_back("CG+r!gr");
    // Rectangle reasoning by GR alone (no box rectangles), as CBSH2-RTC's GR strategy.
    names.push_back("WDG+hrct!gr!no-box");
    return names;
}

// Checks one variant against the oracle on one instance; returns "" or what is wrong.
// With `strict`, reaching a limit on a solvable instance is a failure
// (completeness); otherwise it is allowed when the reported lower bound is sound.
std::string disagreement(const Instance& inst, const mapfv::OracleResult& oracle,
                         const std::string& variant, long long node_limit = 20000,
                         bool strict = true, bool* solved = nullptr) {
    const auto config = config_from_name(variant);
    if (!config) return "unknown variant " + variant;
    Limits limits;
    // Strict runs get a generous clock (under ASan a 20,000-node search takes a while);
    // where a stop with a sound bound is allowed, a stalled search (WDG's pair
    // sub-searches make its nodes slow) may also stop at 3 s.
    limits.time_s = strict ? 60 : 3;
    limits.node_limit = oracle.status == mapfv::OracleStatus::optimal ? node_limit : 100;
    const Result r = solve(inst, *config, limits);
    if (solved) *solved = r.status == SolveStatus::kOptimal;
    if (oracle.status == mapfv::OracleStatus::infeasible) {
        if (r.status == SolveStatus::kOptimal)
            return variant + " returned a plan for an infeasible instance";
        return "";
    }
    if (r.status != SolveStatus::kOptimal) {
        const bool limit = r.status == SolveStatus::kNodeLimit || r.status == SolveStatus::kTimeout;
        if (!strict && limit && r.lower_bound <= oracle.soc) return "";
        return variant + " did not solve it: " + to_string(r.status) + " (lower bound " +
               std::to_string(r.lower_bound) + ", oracle soc " + std::to_string(oracle.soc) + ")";
    }
    if (r.soc != oracle.soc)
        return variant + " soc " + std::to_string(r.soc) + " != optimal " +
               std::to_string(oracle.soc);
    const mapfv::Report report = validate_result(inst, r);
    if (!report.valid()) return variant + " plan rejected: " + first_violation(report);
    if (r.lower_bound != r.soc) return variant + " lower bound differs from soc";
    return "";
}

mapfv::OracleResult oracle_of(const Instance& inst) {
    mapfv::OracleOptions options;
    options.max_expansions = 2'000'000;
    return mapfv::solve_optimal(to_mapfv(inst), options);
}

// Per variant: solvable instances tried, and how many it solved (where a stop at the
// limit is allowed, a variant that always gave up would pass every case).
using SolvedCounts = std::map<std::string, std::pair<int, int>>;

// The optimality property for a set of variants, as a callable for rc::check; with
// `counts`, the solved fractions are recorded there.
auto optimality_property(std::vector<std::string> variants, rc::Gen<test::TinyInstance> gen,
                         long long node_limit = 20000, bool strict = true,
                         std::shared_ptr<SolvedCounts> counts = nullptr) {
    return [variants, gen, node_limit, strict, counts] {
        const test::TinyInstance t = *gen;
        const mapfv::OracleResult oracle = oracle_of(t.instance);
        RC_PRE(oracle.status == mapfv::OracleStatus::optimal ||
               oracle.status == mapfv::OracleStatus::infeasible);
        RC_TAG(oracle.status == mapfv::OracleStatus::optimal ? "solvable" : "infeasible");
        // Completeness within the node limit is required where the optimum is at most
        // kStrictGap above the sum of the agents' distances. CBS's trees grow
        // exponentially in that gap, and random grids sometimes draw instances where
        // agents must back out of dead ends. Two such draws, which every variant (WDG
        // included) leaves at the limit: a 3x6 grid where the optimum is 24 against a
        // sum of distances of 3, and a 2x5 grid with 16 against 4. Above the gap, a stop
        // at the limit is allowed with a sound lower bound, and the limit is the 2,000
        // nodes of the other properties that allow one.
        constexpr long long kStrictGap = 8;
        const bool within_gap =
            oracle.status != mapfv::OracleStatus::optimal ||
            oracle.soc - DistanceTable(t.instance).sum_of_distances() <= kStrictGap;
        RC_CLASSIFY(strict && !within_gap, "optimum far above the distances: a limit stop allowed");
        for (const std::string& v : variants) {
            // Plain CBS (no conflict prioritisation) needs exponentially many nodes on
            // corridors; it must be right when it answers, and sound when it stops.
            const bool plain = !config_from_name(v)->prioritize_conflicts;
            bool solved = false;
            const std::string problem = disagreement(t.instance, oracle, v,
                                                     plain        ? std::min(node_limit, 3000LL)
                                                     : within_gap ? node_limit
                                                                  : std::min(node_limit, 2000LL),
                                                     strict && !plain && within_gap, &solved);
            RC_ASSERT(problem == "");
            if (counts && oracle.status == mapfv::OracleStatus::optimal) {
                auto& [tried, done] = (*counts)[v];
                ++tried;
                done += solved ? 1 : 0;
            }
        }
    };
}

// Prints each variant's solved fraction and requires at least `min_fraction` of the
// solvable cases for the variants with conflict prioritisation (plain CBS: half of it).
// Measured: 95-100 % for every variant on both generators (60 cases, about 25 and 50
// solvable); 75 % keeps a chance failure below 1e-4 with 25 cases and still fails a
// variant that gives up on one case in four.
void require_solved_fractions(const SolvedCounts& counts, double min_fraction) {
    for (const auto& [variant, c] : counts) {
        const auto& [tried, done] = c;
        const double fraction = tried == 0 ? 1.0 : static_cast<double>(done) / tried;
        const bool plain = !config_from_name(variant)->prioritize_conflicts;
        INFO(variant << ": solved " << done << " of " << tried << " solvable cases");
        WARN(variant << ": solved " << done << " of " << tried);
        CHECK(fraction >= (plain ? min_fraction / 2 : min_fraction));
    }
}

}  // namespace

// Up to 3 agents every variant with conflict prioritisation must finish within the
// node limit (completeness) unless the optimum is far above the agents' distances
// (see optimality_property).
TEST_CASE("properties: every variant is optimal and complete on tiny grids (vs the oracle)") {
    rc::prop("random grids 1x2..6x6, 1-3 agents",
             optimality_property(variants_under_test(), test::tiny_instance(3)));
}

// In corridors CBS-style search can need far more than 20,000 nodes even for three
// agents (e.g. a 6x3 corridor with two pockets where the optimum is 5 above the root's
// lower bound: every variant stops at the limit there), so here a stop at the node
// limit (2,000: stalled WDG searches are what costs time under the sanitizers) is
// allowed when the lower bound is sound; every answer must be optimal.
// The slowest property (WDG's pair sub-searches on corridors): two ctest entries, half
// of the variants each, so that the two cores share it.
namespace {
std::vector<std::string> half_of_the_variants(int which) {
    std::vector<std::string> half;  // every other one: the slow WDG variants are adjacent
    const std::vector<std::string> all = variants_under_test();
    for (std::size_t i = static_cast<std::size_t>(which); i < all.size(); i += 2)
        half.push_back(all[i]);
    return half;
}
}  // namespace

TEST_CASE(
    "properties: every variant is optimal on corridors with pockets (vs the oracle), first half",
    "[slow]") {
    auto counts = std::make_shared<SolvedCounts>();
    rc::prop("corridors with side pockets",
             optimality_property(half_of_the_variants(0), test::corridor_with_pockets(), 2000,
                                 false, counts));
    require_solved_fractions(*counts, 0.75);
}

TEST_CASE(
    "properties: every variant is optimal on corridors with pockets (vs the oracle), second half",
    "[slow]") {
    auto counts = std::make_shared<SolvedCounts>();
    rc::prop("corridors with side pockets",
             optimality_property(half_of_the_variants(1), test::corridor_with_pockets(), 2000,
                                 false, counts));
    require_solved_fractions(*counts, 0.75);
}

// With 4-5 agents a variant may stop at the node limit with a sound lower bound; every
// answer it gives must be optimal and valid.
TEST_CASE(
    "properties: every variant is optimal on tiny grids with up to 5 agents (vs the oracle)") {
    auto counts = std::make_shared<SolvedCounts>();
    rc::prop(
        "random grids 1x2..6x6, 1-5 agents",
        optimality_property(variants_under_test(), test::tiny_instance(5), 2000, false, counts));
    require_solved_fractions(*counts, 0.75);
}

TEST_CASE("properties: same instance, config and seed give the same plan and counts") {
    rc::prop("determinism", [] {
        const test::TinyInstance t = *test::any_tiny_instance();
        const std::string variant = *rc::gen::elementOf(variants_under_test());
        const std::uint64_t seed = *rc::gen::element<std::uint64_t>(0, 1, 12345);
        Limits limits;
        limits.node_limit = 200;
        limits.time_s = 1e6;  // determinism is promised for runs the clock does not cut
        limits.seed = seed;
        const auto config = config_from_name(variant);
        const Result a = solve(t.instance, *config, limits);
        const Result b = solve(t.instance, *config, limits);
        RC_ASSERT(a.status == b.status);
        RC_ASSERT(a.plan == b.plan);
        RC_ASSERT(a.stats.ct_expanded == b.stats.ct_expanded);
        RC_ASSERT(a.stats.ct_generated == b.stats.ct_generated);
        RC_ASSERT(a.stats.ll_expanded == b.stats.ll_expanded);
    });
}

// A child keeps the classification of its parent's conflicts between agents whose
// paths and constraints it did not change (search.cpp). With the self-check on, each
// kept class is classified afresh and compared; the check must not change the search.
TEST_CASE("properties: classes kept from the parent equal a fresh classification") {
    rc::prop("kept classes", [] {
        const test::TinyInstance t = *test::any_tiny_instance();
        const std::string variant = *rc::gen::elementOf(variants_under_test());
        Limits limits;
        limits.node_limit = 300;
        limits.time_s = 1e6;
        const auto config = config_from_name(variant);
        const Result plain = solve(t.instance, *config, limits);
        limits.check_kept_classes = true;
        const Result checked = solve(t.instance, *config, limits);
        RC_CLASSIFY(checked.stats.ct_expanded > 1, "more than one expansion");
        RC_ASSERT(checked.stats.kept_class_mismatches == 0);
        RC_ASSERT(checked.status == plain.status);
        RC_ASSERT(checked.plan == plain.plan);
        RC_ASSERT(checked.stats.ct_expanded == plain.stats.ct_expanded);
        RC_ASSERT(checked.stats.ll_expanded == plain.stats.ll_expanded);
    });
}

TEST_CASE("properties have teeth: the unsafe reproductions are caught by the optimality property") {
    // The paper's last sentence: head-on vertex conflicts split without the
    // additional nodes. It loses the optimum on a corridor with one pocket (7 -> 9,
    // see proofs/README.md, graph G2), which the corridor generator finds.
    // Each check runs at most 500 cases with a fixed seed; the property must fail.
    for (std::uint64_t seed : {1, 2, 3}) {
        CHECK(test::property_fails(optimality_property({"ICBS+h!unsafe:no-additional-nodes"},
                                                       test::corridor_with_pockets()),
                                   500, seed));
        // A split whose second child drops its constraint never resolves the conflict (the
        // search stalls at the node limit on a solvable instance).
        CHECK(test::property_fails(
            optimality_property({"ICBS!unsafe:dropped-constraint"}, test::tiny_instance(3), 300),
            500, seed));
    }
    // And the safe variants pass the very same property with the same budget.
    CHECK_FALSE(test::property_fails(optimality_property({"ICBS+h"}, test::corridor_with_pockets()),
                                     200, 1));
}

TEST_CASE("properties: the corridor instance of Coq's graph G2 (regression)") {
    // A - B - C with a pocket S below B; a_i: A -> C, a_j: C -> A. Optimum 7.
    Instance inst;
    inst.grid = parse_map("type octile\nheight 2\nwidth 3\nmap\n...\n@.@\n", "g2.map");
    inst.starts = {inst.grid.cell(0, 0), inst.grid.cell(2, 0)};
    inst.goals = {inst.grid.cell(2, 0), inst.grid.cell(0, 0)};
    const mapfv::OracleResult oracle = oracle_of(inst);
    REQUIRE(oracle.status == mapfv::OracleStatus::optimal);
    CHECK(oracle.soc == 7);
    for (const std::string& v : variants_under_test()) {
        INFO(v);
        CHECK(disagreement(inst, oracle, v) == "");
    }
    const auto unsafe = config_from_name("ICBS+h!unsafe:no-additional-nodes");
    const Result r = solve(inst, *unsafe, {});
    CHECK(r.status == SolveStatus::kOptimal);
    CHECK(r.soc == 9);  // the optimum is lost
    CHECK(r.solver == "ICBS+h!unsafe:no-additional-nodes");
}
