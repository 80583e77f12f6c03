// Certified answers (docs/certificates.md): every variant's certificate on the tiny
// property instances is verified by mapf-certify's library (written independently of
// the solver), with the oracle's optimum; the unsafe reproductions that return a wrong
// optimum write certificates the checker rejects; and no mutated certificate verifies
// a false statement.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <set>

#include "audit/validation.hpp"
#include "cbs/split_rules.hpp"
#include "properties/tiny.hpp"
#include "support/certificates.hpp"
#include "support/instances.hpp"

using namespace hocbs;
using namespace hocbs::test;

namespace {

std::vector<std::string> certified_variants() {
    std::vector<std::string> names = variant_names();
    for (const char* extra : {"ICBS+h!full-id", "WDG+hrct!no-bp", "CBS!bp", "WDG+hrct!pair-nodes=1",
                              "WDG+hrct!no-pseudo", "WDG+hrct!headon-first",
                              "WDG+hrct!no-feasibility", "WDG+hrct!gr", "ICBS+r!gr"})
        names.push_back(extra);
    return names;
}

std::optional<long long> optimum_of(const Instance& inst, bool& decided) {
    mapfv::OracleOptions options;
    options.max_expansions = 2'000'000;
    const mapfv::OracleResult o = mapfv::solve_optimal(to_mapfv(inst), options);
    decided =
        o.status == mapfv::OracleStatus::optimal || o.status == mapfv::OracleStatus::infeasible;
    if (o.status == mapfv::OracleStatus::optimal) return o.soc;
    return std::nullopt;
}

}  // namespace

TEST_CASE("certificates: every variant's certificate verifies, with the oracle's optimum",
          "[slow]") {
    rc::prop("certified answers on tiny instances", [] {
        const Instance inst = (*any_tiny_instance()).instance;
        bool decided = false;
        const std::optional<long long> optimum = optimum_of(inst, decided);
        RC_PRE(decided);
        for (const std::string& v : certified_variants()) {
            Limits limits;
            limits.node_limit = 300;  // past it, a lower-bound certificate
            limits.time_s = 30;
            const Certified c = certified_solve(inst, v, limits);
            if (c.certificate.empty()) {
                // Only results without a certificate: no solution, or a search that
                // stopped before its first node.
                RC_ASSERT(c.result.status == SolveStatus::kInfeasible || c.result.proof_tree < 0);
                continue;
            }
            const auto r =
                check_certificate(c, c.certificate, static_cast<std::size_t>(inst.num_agents()));
            RC_LOG() << v << ": " << r.summary() << "\n";
            RC_ASSERT(r.verified());
            if (c.result.status == SolveStatus::kOptimal) {
                RC_ASSERT(r.optimal);
                RC_ASSERT(optimum.has_value());
                RC_ASSERT(r.value == *optimum);
            } else {
                RC_ASSERT(!optimum || r.value <= *optimum);
            }
        }
    });
}

TEST_CASE(
    "certificates: a guarded late rectangle (!rect-late, not proved) is rejected, the rest "
    "verifies") {
    rc::prop("WDG+hrct!rect-late", [] {
        const Instance inst = (*tiny_instance()).instance;
        Limits limits;
        limits.node_limit = 2000;
        const Certified c = certified_solve(inst, "WDG+hrct!rect-late", limits);
        RC_PRE(!c.certificate.empty());
        const auto r =
            check_certificate(c, c.certificate, static_cast<std::size_t>(inst.num_agents()));
        const bool guarded = c.certificate.find("\"rectangle_guarded\"") != std::string::npos;
        RC_CLASSIFY(guarded, "a guarded rectangle");
        if (guarded) {
            RC_ASSERT(!r.verified());
            RC_ASSERT(r.flaw.message.find("rectangle_guarded") != std::string::npos);
        } else {
            RC_ASSERT(r.verified());
        }
    });
}

TEST_CASE("certificates: an unsafe reproduction's wrong optimum is rejected by the checker",
          "[slow]") {
    // Every unsafe reproduction on seeded tiny instances: where it answers a wrong
    // optimum, its certificate must be rejected; wherever it used its unsafe rule, too.
    for (const char* variant :
         {"ICBS+h!unsafe:no-additional-nodes", "WDG+h!unsafe:lemma4-as-printed",
          "CBS!unsafe:dropped-constraint", "WDG+r!unsafe:rectangle-unguarded"}) {
        INFO(variant);
        int wrong = 0, unsafe_used = 0;
        for (std::uint64_t seed = 1; seed <= 400 && wrong < 2; ++seed) {
            audit::SeededChoices choices(seed);
            const std::optional<Instance> inst =
                seed % 2 ? std::optional<Instance>(audit::tiny_grid(choices))
                         : audit::corridor_with_pockets(choices);
            if (!inst || !inst->structural_problem().empty()) continue;
            bool decided = false;
            const std::optional<long long> optimum = optimum_of(*inst, decided);
            if (!decided) continue;
            Limits limits;
            limits.node_limit = 300;
            const Certified c = certified_solve(*inst, variant, limits);
            if (c.certificate.empty()) continue;
            const auto r =
                check_certificate(c, c.certificate, static_cast<std::size_t>(inst->num_agents()));
            const bool is_wrong =
                c.result.status == SolveStatus::kOptimal && (!optimum || c.result.soc != *optimum);
            const bool used = c.certificate.find("\"unsafe_") != std::string::npos;
            INFO("seed " << seed << ": " << r.summary());
            if (is_wrong) {
                ++wrong;
                CHECK(!r.verified());
            }
            if (used) {
                ++unsafe_used;
                CHECK(!r.verified());
            }
            CHECK((!r.verified() || claim_is_true(c.certificate, optimum)));
        }
        // The reproductions of known counterexamples are found (the unguarded rectangle
        // has none yet: only its use of the unsafe rule is checked).
        if (std::string(variant).find("rectangle") == std::string::npos)
            CHECK(wrong + unsafe_used > 0);
    }
}

TEST_CASE("certificates: no mutant verifies a false statement, and most mutants are rejected") {
    rc::prop("mutated certificates", [] {
        const Instance inst = (*any_tiny_instance()).instance;
        bool decided = false;
        const std::optional<long long> optimum = optimum_of(inst, decided);
        RC_PRE(decided);
        const std::string variant =
            *rc::gen::element<std::string>("CBS", "ICBS", "ICBS+h", "CG+hr", "WDG+hrct", "WDG+rct");
        Limits limits;
        limits.node_limit = *rc::gen::element(3, 2000);  // also lower-bound certificates
        const Certified c = certified_solve(inst, variant, limits);
        RC_PRE(!c.certificate.empty());
        const Mutation kind =
            *rc::gen::element(Mutation::kConstraint, Mutation::kDropChild, Mutation::kSwapRule,
                              Mutation::kRaiseBound, Mutation::kClaim);
        const std::optional<std::string> mutant = mutate(c.certificate, kind, [](std::size_t n) {
            return *rc::gen::inRange<std::size_t>(0, n);
        });
        RC_PRE(mutant.has_value());
        const auto r = check_certificate(c, *mutant, static_cast<std::size_t>(inst.num_agents()));
        RC_CLASSIFY(r.verified(), "the mutant still verifies");
        RC_TAG(to_string(kind));
        if (r.verified()) RC_ASSERT(claim_is_true(*mutant, optimum));
    });
}

TEST_CASE("certificates: the mutations have teeth (a raised claim is always rejected)") {
    // Deterministic: on the bundled corridor with a pocket, every variant's claim raised
    // by one is rejected.
    const Instance inst = test::bundled("corridor-pocket", 2);
    for (const char* v : {"CBS", "ICBS+h", "WDG+hrct"}) {
        INFO(v);
        const Certified c = certified_solve(inst, v, Limits{});
        REQUIRE(!c.certificate.empty());
        const auto mutant =
            mutate(c.certificate, Mutation::kClaim, [](std::size_t) { return std::size_t{0}; });
        REQUIRE(mutant);
        const auto r = check_certificate(c, *mutant, static_cast<std::size_t>(inst.num_agents()));
        CHECK(!r.verified());
        CHECK(check_certificate(c, c.certificate, static_cast<std::size_t>(inst.num_agents()))
                  .verified());
    }
}

TEST_CASE("certificates: the checker knows exactly the rules the registry marks certified") {
    std::set<std::string> certified, known;
    for (const SplitRule* r : all_split_rules())
        if (r->certified) certified.insert(r->name);
    for (const std::string& name : mapfv::cert::known_rules()) known.insert(name);
    CHECK(certified == known);
    CHECK(known.count("corridor") == 1);
    CHECK(known.count("rectangle_guarded") == 0);
    CHECK(known.count("unsafe_head_on_vertex_as_printed") == 0);
}
