// Property 4 of the audit: for each split rule the solver uses (plain CBS, Lemmas 1-4)
// and for the paper's transcription (instances/lemmas/paper.json), exhaustively over
// small grids and horizons: every conflict-free pair of paths satisfies some child's
// constraint set, and every child excludes the conflict. The unsafe reproductions
// must be caught (the checks have teeth, property 7). Coq: proofs/Splits.v.
#include <catch2/catch.hpp>

#include "audit/lemma_check.hpp"
#include "audit/rule_spec.hpp"
#include "cbs/split_rules.hpp"
#include "io/input_error.hpp"
#include "reasoning/head_on.hpp"
#include "support/instances.hpp"

using namespace hocbs;

namespace {
LemmaVerdict audit(const SplitRule& rule) {
    static const std::vector<LemmaGraph> graphs = default_lemma_graphs();
    return check_split_rule(rule, graphs, 3);
}
}  // namespace

TEST_CASE("split lemmas: cbs_vertex and cbs_edge (plain CBS)") {
    CHECK(audit(cbs_vertex_rule()).holds);
    CHECK(audit(cbs_edge_rule()).holds);
}

TEST_CASE("split lemmas: semi_head_on_edge (Lemma 1)") {
    CHECK(audit(semi_head_on_edge_rule()).holds);
}

TEST_CASE("split lemmas: head_on_edge (Lemma 2)") { CHECK(audit(head_on_edge_rule()).holds); }

TEST_CASE("split lemmas: semi_head_on_vertex (Lemma 3)") {
    CHECK(audit(semi_head_on_vertex_rule()).holds);
}

TEST_CASE("split lemmas: head_on_vertex (Lemma 4, corrected)") {
    CHECK(audit(head_on_vertex_rule()).holds);
}

TEST_CASE("split lemmas: the unsafe reproductions are caught with a counterexample") {
    for (const SplitRule* rule : solver_split_rules()) {
        if (rule->safe) continue;
        INFO(rule->name);
        const LemmaVerdict v = audit(*rule);
        CHECK_FALSE(v.holds);
        REQUIRE(v.counterexample);
    }
    // Lemma 4 as printed loses the pair "a_i at v_pre at t and at v at t+1, a_j at v
    // at t and at v_post at t+1" (they follow each other), as proofs/Counterexamples.v
    // proves on graph G1.
    const LemmaVerdict printed = audit(head_on_vertex_as_printed_rule());
    REQUIRE(printed.counterexample);
    const LemmaCounterexample& c = *printed.counterexample;
    CHECK(c.problem == "no child admits this conflict-free pair");
    CHECK(cell_at(c.path_i, c.binding.t) == c.binding.v_pre);
    CHECK(cell_at(c.path_i, c.binding.t + 1) == c.binding.v);
    CHECK(cell_at(c.path_j, c.binding.t) == c.binding.v);
    CHECK(cell_at(c.path_j, c.binding.t + 1) == c.binding.v_post);
    // The deliberately broken rule is caught by the "excludes the conflict" check.
    CHECK(audit(dropped_constraint_rule()).counterexample->problem ==
          "child 2 admits a pair that still has the conflict");
}

TEST_CASE("split lemmas: the paper's transcription (instances/lemmas/paper.json)") {
    const std::vector<RuleSpec> specs = read_rule_specs(test::instance_path("lemmas/paper.json"));
    REQUIRE(specs.size() >= 5);
    for (const RuleSpec& spec : specs) {
        INFO(spec.rule.name << ": " << spec.rule.source);
        REQUIRE(!spec.expect.empty());
        CHECK(audit(spec.rule).holds == (spec.expect == "holds"));
    }
    // The transcription of Lemmas 1-3 and the corrected Lemma 4 are exactly the rules
    // the solver instantiates (so what is audited is what runs).
    auto find = [&](const std::string& name) -> const SplitRule& {
        for (const RuleSpec& s : specs)
            if (s.rule.name == name) return s.rule;
        FAIL("no rule " << name);
        throw;
    };
    CHECK(find("lemma1_as_printed").children == semi_head_on_edge_rule().children);
    CHECK(find("lemma2_as_printed").children == head_on_edge_rule().children);
    CHECK(find("lemma3_as_printed").children.size() == 3);
    CHECK(find("lemma4_as_printed").children.size() == 4);
    // Same children, up to order: compare as sets.
    auto as_set = [](const SplitRule& r) {
        std::vector<std::vector<ConstraintPattern>> c = r.children;
        auto key = [](const std::vector<ConstraintPattern>& v) {
            std::string k;
            for (const auto& p : v) k += to_paper_notation(p);
            return k;
        };
        std::vector<std::string> keys;
        for (const auto& v : c) keys.push_back(key(v));
        std::sort(keys.begin(), keys.end());
        return keys;
    };
    CHECK(as_set(find("lemma3_as_printed")) == as_set(semi_head_on_vertex_rule()));
    CHECK(as_set(find("lemma4_corrected")) == as_set(head_on_vertex_rule()));
    CHECK(as_set(find("lemma4_as_printed")) == as_set(head_on_vertex_as_printed_rule()));
}

TEST_CASE("split lemmas: malformed rule files are rejected with the rule and constraint named") {
    const char* bad[][2] = {
        {R"({"rules": [{"name": "x", "conflict": "vertex", "children": [["<a_k, v, t>"]]}]})",
         "r.json: rule 'x', child 1, constraint 1: unknown agent 'a_k' (expected a_i or a_j) in "
         "'<a_k, v, t>'"},
        {R"({"rules": [{"name": "x", "conflict": "edge", "children": [["<a_i, v_pre, v, t>"]]}]})",
         "r.json: rule 'x', child 1, constraint 1: v_pre/v_post exist only for vertex conflicts"},
        {R"({"rules": [{"name": "x", "conflict": "vertex", "children": [["<a_i, v, t+2>"]]}]})",
         "r.json: rule 'x', child 1, constraint 1: unknown time 't+2' (expected t or t+1) in "
         "'<a_i, v, t+2>'"},
        {R"({"rules": [{"name": "x", "conflict": "swap", "children": [[]]}]})",
         "r.json: rule 'x': \"conflict\" must be \"vertex\" or \"edge\""},
        {R"({"rules": 3})", "r.json: expected an object with a \"rules\" array"},
    };
    for (auto& [text, message] : bad) {
        try {
            parse_rule_specs(text, "r.json");
            FAIL("accepted: " << text);
        } catch (const InputError& e) {
            CHECK(std::string(e.what()) == message);
        }
    }
}
