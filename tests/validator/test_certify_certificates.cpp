// mapf-certify on certificates written by hand (data/cert/*.jsonl and some written
// here) for tiny instances whose optima come from the validator's exact oracle: each
// verifies with the bound computed by hand; then mutants of each (one constraint, a
// child, a rule, a bound, the claim, the plan, a digest, k, the end record, the
// order of records, ...) are rejected with a message naming the flaw, except the
// mutants that are still true proofs (said so at each).
#include <catch2/catch.hpp>

#include "cert_helpers.hpp"
#include "helpers.hpp"

using namespace mapfv;
using ctest::Cert;
using ctest::Inst;
using ctest::load;
using ctest::verdict;
using ctest::written;

namespace {

const Inst kSwap{"swap", 2}, kCorridor{"corridor", 2}, kTarget{"target", 2}, kTcorr{"tcorr", 2},
    kGrid4{"grid4", 2}, kGrid3{"grid3", 3};

std::int64_t oracle_optimum(const Inst& inst) {
    const Grid g = parse_map(inst.map(), inst.name + ".map");
    const Instance in = parse_scen(inst.scen(), inst.name + ".scen", g, inst.k);
    const OracleResult r = solve_optimal(in);
    REQUIRE(r.status == OracleStatus::optimal);
    return r.soc;
}

void rejected_with(const Cert& c, const std::string& piece) {
    const std::string v = verdict(c);
    INFO(v);
    CHECK(v.rfind("rejected: ", 0) == 0);
    CHECK_THAT(v, Catch::Contains(piece));
}

struct FileCase {
    const char* file;
    Inst inst;
    const char* summary;
    std::int64_t bound;  // the main tree's verified bound, computed by hand
};

const FileCase kFiles[] = {
    {"swap-cbs.jsonl", kSwap, "verified: optimal SOC 6", 6},
    {"swap-lower-bound.jsonl", kSwap, "verified: SOC >= 5", 5},
    {"swap-pseudo-corridor.jsonl", kSwap, "verified: SOC >= 5", 5},
    {"corridor.jsonl", kCorridor, "verified: optimal SOC 8", 8},
    {"corridor-head-on.jsonl", kCorridor, "verified: SOC >= 7", 7},
    {"target.jsonl", kTarget, "verified: optimal SOC 4", 4},
    {"target-corridor.jsonl", kTcorr, "verified: optimal SOC 14", 14},
    {"rectangle.jsonl", kGrid4, "verified: optimal SOC 9", 9},
    {"generalised-rectangle.jsonl", kGrid4, "verified: optimal SOC 9", 9},
    {"wdg-pair-tree.jsonl", kGrid3, "verified: optimal SOC 8", 8},
    {"wdg-dependent.jsonl", kGrid3, "verified: SOC >= 7", 7},
    {"wdg-deep.jsonl", kGrid3, "verified: optimal SOC 8", 8},
};

}  // namespace

TEST_CASE("certify: every hand-written certificate verifies, with the bound computed by hand",
          "[certify][cert]") {
    for (const FileCase& f : kFiles) {
        INFO(f.file);
        const Cert c = load(f.file, f.inst);
        const auto r = ctest::run(c);
        CHECK(r.summary() == f.summary);
        REQUIRE(r.bound);
        CHECK(*r.bound == f.bound);
        // The claim is true: optimal claims are the oracle's optimum, lower bounds below it.
        const std::int64_t opt = oracle_optimum(f.inst);
        if (r.optimal)
            CHECK(r.value == opt);
        else
            CHECK(r.value <= opt);
        CHECK(r.stats.nodes >= 1);
        // The same through the files.
        const auto rf = mapfv::cert::certify_files(
            ctest::data_dir() + f.file, ctest::data_dir() + f.inst.name + ".map",
            ctest::data_dir() + f.inst.name + ".scen", f.inst.k);
        CHECK(rf.summary() == f.summary);
    }
}

TEST_CASE("certify: mutants of the plain CBS tree (vertex and edge splits)", "[certify][cert]") {
    const Cert base = load("swap-cbs.jsonl", kSwap);
    REQUIRE(verdict(base) == "verified: optimal SOC 6");
    SECTION("one constraint of a child") {
        rejected_with(
            Cert(base).replace_in("\"node\": 3,", "[1, 0], 2]", "[1, 0], 3]"),
            "node 1 (tree 0, line 4, rule cbs_edge): the first child (node 3) adds {[\"edge\", 0, "
            "[0, 0], [1, 0], "
            "3]} but the rule's set for this binding is {[\"edge\", 0, [0, 0], [1, 0], 2]}");
    }
    SECTION("a child constraint on the other agent") {
        rejected_with(Cert(base).replace_in("\"node\": 1,", "[\"vertex\", 0,", "[\"vertex\", 1,"),
                      "node 0 (tree 0, line 3, rule cbs_vertex): the first child (node 1) adds");
    }
    SECTION("a child dropped from the file") {
        Cert c(base);
        c.drop(c.line_with("\"node\": 6,")).recount();
        rejected_with(c,
                      "node 2 (tree 0, line 7, rule cbs_edge): its split names child 6, which is "
                      "not in the file");
    }
    SECTION("a child dropped from the split") {
        rejected_with(Cert(base).replace_in("\"node\": 2,", "[5, 6]", "[5]"),
                      "a cbs_edge split has 2 children, this one names 1");
    }
    SECTION("another rule: its binding does not fit") {
        rejected_with(Cert(base).replace_in("\"node\": 0,", "cbs_vertex", "cbs_edge"),
                      "the binding lacks \"u\"");
    }
    SECTION("another rule with the same binding: its sets differ") {
        rejected_with(Cert(base).replace_in("\"node\": 1,", "cbs_edge", "semi_head_on_edge"),
                      "rule semi_head_on_edge): the first child (node 3) adds");
    }
    SECTION("the children of a split in the other order") {
        rejected_with(
            Cert(base).replace_in("\"node\": 0,", "[1, 2]", "[2, 1]"),
            "rule cbs_vertex): the first child (node 2) adds {[\"vertex\", 1, [1, 0], 1]}");
    }
    SECTION("a node's bound above its verified bound") {
        rejected_with(Cert(base).replace_in("\"node\": 3,", "\"bound\": 6", "\"bound\": 7"),
                      "node 3 (tree 0, line 5): its bound 7 is above its verified bound 6");
    }
    SECTION("a node's bound below its verified bound (still a true proof: a weaker statement)") {
        CHECK(verdict(Cert(base).replace_in("\"node\": 3,", "\"bound\": 6", "\"bound\": 2")) ==
              "verified: optimal SOC 6");
    }
    SECTION("the header claims another SOC than its plan's") {
        rejected_with(Cert(base).replace(0, "\"soc\": 6", "\"soc\": 5"),
                      "the plan of the optimal claim has SOC 6, not the claimed 5");
    }
    SECTION("the tree claims another value than the header") {
        rejected_with(Cert(base).replace(1, "\"claim\": 6", "\"claim\": 5"),
                      "tree 0 claims 5 but the header claims 6");
    }
    SECTION("a claim above the verified bound, with a valid plan of that SOC") {
        Cert c(base);
        c.replace(0, "\"soc\": 6", "\"soc\": 7")
            .replace(0, "[0, 1], [0, 0]]", "[0, 1], [0, 1], [0, 0]]");
        c.replace(1, "\"claim\": 6", "\"claim\": 7");
        rejected_with(c,
                      "tree 0 (line 2) claims 7 but its verified bound is 6 (the least over its "
                      "frontier, at node 3, line 5)");
    }
    SECTION("an invalid plan") {
        rejected_with(Cert(base).replace(0, "[[2, 0], [2, 1], [1, 1]", "[[2, 0], [1, 0], [1, 1]"),
                      "the plan of the optimal claim is invalid: vertex conflict: agents 0 and 1 "
                      "both at (1,0) at t=1");
    }
    SECTION("another map or scenario (digests)") {
        const std::string map_sha = mapfv::cert::sha256_hex(kSwap.map());
        Cert c(base);
        c.replace(0, map_sha, std::string(64, '0'));
        rejected_with(c, "another instance: the map's SHA-256 is " + map_sha);
        const std::string scen_sha = mapfv::cert::sha256_hex(kSwap.scen());
        Cert d(base);
        d.replace(0, scen_sha, scen_sha.substr(0, 63) + (scen_sha.back() == '0' ? "1" : "0"));
        rejected_with(d, "another instance: the scenario's SHA-256 is");
        rejected_with(Cert(base).replace(0, scen_sha, "ABC"),
                      "the scen digest must be 64 lower-case hex digits");
    }
    SECTION("another k") {
        rejected_with(Cert(base).replace(0, "\"k\": 2", "\"k\": 1"),
                      "another instance: the certificate is for k = 1 agents, not 2");
    }
    SECTION("the end record removed, or with a wrong count") {
        Cert c(base);
        c.lines.pop_back();
        rejected_with(c, "line 9: truncated: the certificate has no end record (after 8 records)");
        rejected_with(
            Cert(base).replace(9, "8", "9"),
            "line 10: truncated or padded: the end record counts 9 records, the file has 8");
        Cert d(base);
        d.lines.push_back(d.lines[9]);
        rejected_with(d, "line 11: a record after the end record");
    }
    SECTION("records reordered") {
        Cert c(base);
        std::swap(c.lines[3], c.lines[4]);  // node 3 before its parent node 1
        rejected_with(c, "node 3 (tree 0, line 4): its parent 1 is not a node given before it");
        Cert d(base);
        std::swap(d.lines[1], d.lines[2]);  // the root before its tree
        rejected_with(d, "node 0 (line 2): tree 0 is not defined before this node");
    }
    SECTION("ids used twice, unknown parents, second roots, orphans") {
        rejected_with(Cert(base).replace_in("\"node\": 4,", "\"node\": 4,", "\"node\": 3,"),
                      "node id 3 is used twice");
        rejected_with(Cert(base).replace_in("\"node\": 4,", "\"parent\": 1", "\"parent\": 77"),
                      "its parent 77 is not a node given before it");
        Cert c(base);
        c.insert(8, "{\"node\": 7, \"tree\": 0, \"parent\": null, \"add\": []}").recount();
        rejected_with(c, "a second root of tree 0 (the first is node 0)");
        Cert d(base);
        d.insert(8, "{\"node\": 7, \"tree\": 0, \"parent\": 3, \"add\": []}").recount();
        rejected_with(d, "its parent 3 has no split (a frontier node has no children)");
        Cert e(base);
        e.insert(8, "{\"node\": 7, \"tree\": 0, \"parent\": 0, \"add\": []}").recount();
        rejected_with(e, "its parent 0's split does not name it");
        rejected_with(Cert(base).replace_in("\"node\": 2,", "[5, 6]", "[5, 5]"),
                      "the split names child 5 twice");
        rejected_with(Cert(base).replace_in("\"node\": 2,", "[5, 6]", "[5, 1]"),
                      "child 1 is a node given before its parent");
    }
    SECTION("the main tree's root adds constraints") {
        rejected_with(Cert(base).replace_in("\"node\": 0,", "\"add\": []",
                                            "\"add\": [[\"vertex\", 0, [2, 1], 5]]"),
                      "the root of tree 0 (the main tree) must add no constraints");
    }
    SECTION("a tree without nodes cannot prove anything") {
        Cert c(base);
        c.insert(2, "{\"tree\": 5, \"agents\": [0, 1], \"claim\": 1000}").recount();
        rejected_with(c, "tree 5 has no root node");
    }
    SECTION(
        "constraints off the map, on obstacles, with negative or absurd times, on unknown agents") {
        rejected_with(
            Cert(base).replace_in("\"node\": 3,", "[[\"edge\", 0, [0, 0]", "[[\"edge\", 0, [0, 9]"),
            "constraint 0 of \"add\" (\"edge\")'s first cell [0, 9] is off the 3x2 map");
        rejected_with(Cert(base).replace_in("\"node\": 3,", "[1, 0], 2]", "[1, 0], -1]"),
                      "time -1 is negative");
        rejected_with(Cert(base).replace_in("\"node\": 3,", "[1, 0], 2]", "[1, 0], 1000000000]"),
                      "refused: constraint 0 of \"add\" (\"edge\")'s time 1000000000 is above the "
                      "largest time the checker "
                      "accepts, 1000000");
        rejected_with(Cert(base).replace_in("\"node\": 3,", "[1, 0], 2]", "[1, 0], 2.5]"),
                      "must be a whole number, not a fraction");
        rejected_with(Cert(base).replace_in("\"node\": 3,", "[\"edge\", 0,", "[\"edge\", 2,"),
                      "agent 2 is not an agent of tree 0");
        rejected_with(Cert(base).replace_in("\"node\": 3,", "\"edge\"", "\"positive\""),
                      "has an unknown kind \"positive\"");
        rejected_with(Cert(base).replace_in("\"node\": 3,", "\"node\": 3",
                                            "\"node\": 100000000000000000000000"),
                      "the node id must be a whole number from 0 to");
    }
    SECTION("unknown keys, rules, formats and versions") {
        rejected_with(Cert(base).replace_in("\"node\": 3,", "\"bound\"", "\"guard\""),
                      "the node record has an unknown key \"guard\"");
        rejected_with(Cert(base).replace_in("\"node\": 0,", "cbs_vertex", "unsafe_cbs_vertex"),
                      "unknown rule \"unsafe_cbs_vertex\" (an unsafe reproduction: its splits lose "
                      "solutions)");
        rejected_with(Cert(base).replace(0, "hocbs-certificate", "drat"),
                      "unknown format \"drat\"");
        rejected_with(Cert(base).replace(0, "\"version\": 1", "\"version\": 2"),
                      "unknown certificate version 2");
        rejected_with(Cert(base).replace(0, "\"optimal\"", "\"optimalish\""),
                      "unknown claim kind \"optimalish\"");
        rejected_with(Cert(base).replace(1, "{\"tree\"", "{\"forest\""),
                      "a record of an unknown kind");
        rejected_with(
            Cert(base).replace_in("\"node\": 3,", "\"bound\": 6}", "\"bound\": 6, \"bound\": 5}"),
            "the key \"bound\" appears twice in one object");
    }
}

TEST_CASE("certify: the lower-bound claim and its mutants", "[certify][cert]") {
    const Cert base = load("swap-lower-bound.jsonl", kSwap);
    REQUIRE(verdict(base) == "verified: SOC >= 5");
    rejected_with(Cert(base)
                      .replace(0, "\"bound\": 5", "\"bound\": 6")
                      .replace(1, "\"claim\": 5", "\"claim\": 6"),
                  "tree 0 (line 2) claims 6 but its verified bound is 5");
    // A lower claim is a weaker, still true statement.
    CHECK(verdict(Cert(base)
                      .replace(0, "\"bound\": 5", "\"bound\": 3")
                      .replace(1, "\"claim\": 5", "\"claim\": 3")) == "verified: SOC >= 3");
    // Dropping a child and its record: the split is no longer the rule's.
    Cert c(base);
    c.drop(c.line_with("\"node\": 12,")).replace_in("\"node\": 10,", "[11, 12]", "[11]").recount();
    rejected_with(c, "a cbs_vertex split has 2 children, this one names 1");
}

TEST_CASE("certify: mutants of the corridor split", "[certify][cert]") {
    const Cert base = load("corridor.jsonl", kCorridor);
    REQUIRE(verdict(base) == "verified: optimal SOC 8");
    rejected_with(Cert(base).replace_in("\"node\": 1,", "0, 4]", "0, 5]"),
                  "rule corridor): the first child (node 1)'s range ends at 5, after min(b1 - 1, "
                  "t2 + L) = min(infinity - 1, "
                  "2 + 2) = 4 (b1: agent 0's earliest arrival at [2, 0] never moving [1, 0] -> [2, "
                  "0]; t2: agent 1's earliest "
                  "arrival at [0, 0])");
    rejected_with(Cert(base).replace_in("\"node\": 2,", "0, 4]", "0, null]"),
                  "range ends at null (forever), after min(b2 - 1, t1 + L)");
    // A shorter range is still a correct split, but proves only 7 (first seen at the
    // child's own bound, then at the claim).
    rejected_with(Cert(base).replace_in("\"node\": 1,", "0, 4]", "0, 3]"),
                  "node 1 (tree 0, line 4): its bound 8 is above its verified bound 7");
    rejected_with(Cert(base)
                      .replace_in("\"node\": 1,", "0, 4]", "0, 3]")
                      .replace_in("\"node\": 1,", "\"bound\": 8", "\"bound\": 7"),
                  "tree 0 (line 2) claims 8 but its verified bound is 7");
    rejected_with(
        Cert(base).replace_in("\"node\": 0,", "\"a1\": 0, \"a2\": 1", "\"a1\": 1, \"a2\": 0"),
        "the first child (node 1) adds {[\"range\", 0, [2, 0], 0, 4]} but the rule's set is "
        "{[\"range\", 1, [2, 0], 0, R]}");
    // (2,0) has the free neighbour (2,1): not an inner cell of a corridor.
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[[0, 0], [1, 0], [2, 0]]",
                                        "[[1, 0], [2, 0], [3, 0]]"),
                  "inner chain cell [2, 0] (x_1) has the free neighbour [2, 1], which is neither "
                  "x_0 nor x_2");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[[0, 0], [1, 0], [2, 0]]",
                                        "[[0, 0], [1, 0], [0, 0]]"),
                  "chain cell [0, 0] appears twice");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[[0, 0], [1, 0], [2, 0]]",
                                        "[[0, 0], [1, 1], [2, 0]]"),
                  "chain cell 1 [1, 1] is an obstacle ('@')");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"corridor\"", "\"pseudo_corridor\""),
                  "a pseudo-corridor's chain is [e0, e1], this one has 3 cells");
}

TEST_CASE("certify: the corridor's start condition", "[certify][cert]") {
    // A 1x5 corridor with a pocket below each end; agent 0 starts on (1,0), agent 1 on
    // (3,0), both inner cells. With the chain from (4,0) to (0,0), a1 = agent 1 is
    // x_1 and a2 = agent 0 is x_3: allowed (b1 = b2 = infinity, t1 = t2 = 3, L = 4).
    // The instance is infeasible (they cannot pass), so any lower bound is true.
    const Inst row{"row5", 2};
    const Cert ok = written(row, "{\"kind\": \"lower_bound\", \"bound\": 13}",
                            {"{\"tree\": 0, \"agents\": [0, 1], \"claim\": 13}",
                             "{\"node\": 0, \"tree\": 0, \"parent\": null, \"add\": [], \"split\": "
                             "{\"rule\": \"corridor\", "
                             "\"binding\": {\"a1\": 1, \"a2\": 0, \"chain\": [[4, 0], [3, 0], [2, "
                             "0], [1, 0], [0, 0]]}, "
                             "\"children\": [1, 2]}}",
                             "{\"node\": 1, \"tree\": 0, \"parent\": 0, \"add\": [[\"range\", 1, "
                             "[0, 0], 0, 7]], \"bound\": 13}",
                             "{\"node\": 2, \"tree\": 0, \"parent\": 0, \"add\": [[\"range\", 0, "
                             "[4, 0], 0, 7]], \"bound\": 13}"});
    CHECK(verdict(ok) == "verified: SOC >= 13");
    rejected_with(Cert(ok).replace_in("\"node\": 1,", "0, 7]", "0, 8]"),
                  "after min(b1 - 1, t2 + L) = min(infinity - 1, 3 + 4) = 7");
    // The chain the other way round: a1 (agent 1) is x_3 and a2 (agent 0) x_1.
    rejected_with(Cert(ok)
                      .replace_in("\"node\": 0,", "[[4, 0], [3, 0], [2, 0], [1, 0], [0, 0]]",
                                  "[[0, 0], [1, 0], [2, 0], [3, 0], [4, 0]]")
                      .replace_in("\"node\": 1,", "[0, 0]", "[4, 0]")
                      .replace_in("\"node\": 2,", "[4, 0]", "[0, 0]"),
                  "both agents start inside the corridor and a1 (agent 1, at x_3) is not before a2 "
                  "(agent 0, at x_1)");
}

TEST_CASE("certify: mutants of the head-on vertex split", "[certify][cert]") {
    const Cert base = load("corridor-head-on.jsonl", kCorridor);
    REQUIRE(verdict(base) == "verified: SOC >= 7");
    // Lemma 4 as printed (C_3 with v_post) is false: refused.
    rejected_with(Cert(base).replace_in("\"node\": 2,", "[\"edge\", 1, [1, 0], [0, 0], 2]",
                                        "[\"edge\", 1, [1, 0], [2, 0], 2]"),
                  "rule head_on_vertex): the second child (node 2) adds");
    // Without the additional nodes (proofs/README.md: loses solutions).
    Cert c(base);
    c.drop(c.line_with("\"node\": 4,"))
        .drop(c.line_with("\"node\": 2,"))
        .replace_in("\"node\": 0,", "[1, 2, 3, 4]", "[1, 3]")
        .recount();
    rejected_with(c, "a head_on_vertex split has 4 children, this one names 2");
    rejected_with(Cert(base)
                      .replace(0, "\"bound\": 7", "\"bound\": 8")
                      .replace(1, "\"claim\": 7", "\"claim\": 8"),
                  "claims 8 but its verified bound is 7 (the least over its frontier, at node 1");
    rejected_with(Cert(base).replace_in("\"node\": 0,", ", \"v_post\": [2, 0]", ""),
                  "the binding lacks \"v_post\"");
}

TEST_CASE("certify: mutants of the target split and its infeasible child", "[certify][cert]") {
    const Cert base = load("target.jsonl", kTarget);
    REQUIRE(verdict(base) == "verified: optimal SOC 4");
    rejected_with(Cert(base).replace_in("\"node\": 2,", "1, 1]", "1, 2]"),
                  "rule target): the second child (node 2) adds {[\"length_max\", 1, 2]} but the "
                  "rule's set for this binding is "
                  "{[\"length_max\", 1, 1]}");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[1, 2]", "[2, 1]"),
                  "the first child (node 2) adds {[\"length_max\", 1, 1]}");
    // With aj = 0 the rule's sets are on agent 0.
    rejected_with(
        Cert(base).replace_in("\"node\": 0,", "\"ai\": 0, \"aj\": 1", "\"ai\": 1, \"aj\": 0"),
        "the first child (node 1) adds {[\"length_min\", 1, 1]} but the rule's set for this "
        "binding is {[\"length_min\", 0, 1]}");
    rejected_with(
        Cert(base).replace_in("\"node\": 0,", "\"ai\": 0, \"aj\": 1", "\"ai\": 1, \"aj\": 1"),
        "\"ai\" and \"aj\" are the same agent 1");
    // The infeasible child's bound is infinite: any bound there is true.
    CHECK(verdict(Cert(base).replace_in("\"node\": 2,", "]]}", "]], \"bound\": 1000000}")) ==
          "verified: optimal SOC 4");
}

TEST_CASE("certify: mutants of the target corridor split", "[certify][cert]") {
    const Cert base = load("target-corridor.jsonl", kTcorr);
    REQUIRE(verdict(base) == "verified: optimal SOC 14");
    rejected_with(
        Cert(base).replace_in("\"node\": 2,", "1, 7]", "1, 8]"),
        "the second child (node 2) asks cost >= M = 9, above min(c, t + k + 1) = min(8, 5 + 3) = 8 "
        "(c = (agent 1's "
        "earliest arrival at x_0 [1, 1]) + j = 6 + 2; t: agent 0's earliest arrival at [5, 1])");
    // M = 7 is a correct split but proves 13 only; as a lower-bound claim it verifies.
    rejected_with(Cert(base).replace_in("\"node\": 2,", "1, 7]", "1, 6]"),
                  "its bound 14 is above its verified bound 13");
    Cert weaker(base);
    weaker.replace_in("\"node\": 2,", "1, 7]", "1, 6]")
        .replace_in("\"node\": 2,", "14", "13")
        .replace(1, "14", "13");
    weaker.lines[0] = weaker.lines[0].substr(0, weaker.lines[0].find("\"claim\"")) +
                      "\"claim\": {\"kind\": \"lower_bound\", \"bound\": 13}}";
    CHECK(verdict(weaker) == "verified: SOC >= 13");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"j\": 2", "\"j\": 1"),
                  "agent 1's goal [3, 1] is not x_j = [2, 1]");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"j\": 2", "\"j\": 4"),
                  "\"j\" is 4, not an inner index 1 .. 3");
    // (5,1) can only be reached from (4,1): b is infinite, so any range end is allowed;
    // a finite one is a correct split that proves 10 only.
    rejected_with(Cert(base).replace_in("\"node\": 1,", "null", "4"),
                  "claims 14 but its verified bound is 10");
}

TEST_CASE("certify: mutants of the rectangle split", "[certify][cert]") {
    const Cert base = load("rectangle.jsonl", kGrid4);
    REQUIRE(verdict(base) == "verified: optimal SOC 9");
    rejected_with(Cert(base).replace_in("\"node\": 1,", "[2, 2], 3]", "[2, 2], 4]"),
                  "rule rectangle): the children add");
    // Either order of the children is the rule's (still a true proof).
    {
        Cert c(base);
        const std::size_t i = c.line_with("\"node\": 1,"), j = c.line_with("\"node\": 2,");
        const std::string a = c.lines[i].substr(c.lines[i].find("\"add\"")),
                          b = c.lines[j].substr(c.lines[j].find("\"add\""));
        c.lines[i] = c.lines[i].substr(0, c.lines[i].find("\"add\"")) + b;
        c.lines[j] = c.lines[j].substr(0, c.lines[j].find("\"add\"")) + a;
        CHECK(verdict(c) == "verified: optimal SOC 9");
    }
    // c = 0: agent 0 is at (1,1) at time 1, ahead of the schedule c + x' + y' = 2: (i) fails.
    rejected_with(Cert(base)
                      .replace_in("\"node\": 0,", "\"c\": -1", "\"c\": 0")
                      .replace_in("\"node\": 1,", "[2, 2], 3]", "[2, 2], 4]")
                      .replace_in("\"node\": 2,", "[2, 2], 3]", "[2, 2], 4]"),
                  "(i) fails for agent 0 (h) at [0, 1] (normalised [0, 1]): its distance from its "
                  "start is 0, below c + x' + "
                  "y' = 1");
    // R = [1,2] x [2,2]: the cells below R are exactly on h's schedule, which (ii)
    // forbids (Coq: rectangle_needs_wrong_side_condition).
    rejected_with(Cert(base)
                      .replace_in("\"node\": 0,", "\"y0\": 1", "\"y0\": 2")
                      .replace_in("\"node\": 1,", "[2, 1], [2, 2], 3]", "[2, 2], [2, 2], 3]"),
                  "(ii) fails for agent 0 (h) at [1, 1] (normalised [1, 1]): its distance from its "
                  "start is 1, not above c + x' + "
                  "y' = 1");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"c\": -1", "\"c\": -3"),
                  "(iii) fails: c + x0 + y0 = -1 is negative");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"sx\": 1", "\"sx\": 2"),
                  "\"sx\" and \"sy\" must be 1 or -1");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"x1\": 2", "\"x1\": 7"),
                  "the box R has a corner off the map");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"x1\": 2", "\"x1\": 0"),
                  "the box needs x0 <= x1 and y0 <= y1");
    // The guarded (late-entrance) rectangle is not proved: its names and keys are unknown.
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"rectangle\"", "\"rectangle_late\""),
                  "only the on-schedule \"rectangle\" is proved");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"c\": -1", "\"c\": -1, \"late\": true"),
                  "the binding has an unknown key \"late\"");
}

TEST_CASE("certify: mutants of the generalised rectangle split", "[certify][cert]") {
    // The area [1,2] x [1,2] of grid4, tau = x + y - 1 for both agents; agent 0 enters
    // from the left (x = 0), agent 1 from above (y = 0).
    const Cert base = load("generalised-rectangle.jsonl", kGrid4);
    REQUIRE(verdict(base) == "verified: optimal SOC 9");
    // Agent 0's barrier also at (1,2), an entry of its own (from (0,2)): agent 0 can be
    // there in step while agent 1 goes (2,1), (2,2) to its barrier, no cell shared.
    rejected_with(Cert(base).replace_in("\"node\": 1,", "[\"vertex\", 0, [2, 2], 3]",
                                        "[\"vertex\", 0, [2, 2], 3], [\"vertex\", 0, [1, 2], 2]"),
                  "the crossing condition fails: agent 0 can go in step");
    // Barriers at entries of their own agents, (1,2) for agent 0 and (2,1) for agent 1:
    // two one-cell paths that share nothing.
    rejected_with(
        Cert(base)
            .replace_in("\"node\": 1,", "[\"vertex\", 0, [2, 1], 2], [\"vertex\", 0, [2, 2], 3]",
                        "[\"vertex\", 0, [1, 2], 2]")
            .replace_in("\"node\": 2,", "[\"vertex\", 1, [1, 2], 2], [\"vertex\", 1, [2, 2], 3]",
                        "[\"vertex\", 1, [2, 1], 2]"),
        "the crossing condition fails");
    // A time that is not the cell's tau.
    rejected_with(Cert(base).replace_in("\"node\": 1,", "[2, 1], 2]", "[2, 1], 3]"),
                  "the first child (node 1) adds [\"vertex\", 0, [2, 1], 3], which is not "
                  "vertex(0, b, tau(b)) for a cell b of the area");
    // A constraint on the wrong agent, and a cell outside the area.
    rejected_with(Cert(base).replace_in("\"node\": 1,", "[\"vertex\", 0, [2, 1], 2]",
                                        "[\"vertex\", 1, [2, 1], 2]"),
                  "which is not vertex(0, b, tau(b))");
    rejected_with(Cert(base).replace_in("\"node\": 2,", "[1, 2], 2]", "[0, 2], 1]"),
                  "which is not vertex(1, b, tau(b))");
    // (0,2): agent 0 is 1 step from it, agent 1 is 3.
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[2, 2]]}", "[2, 2], [0, 2]]}"),
                  "area cell [0, 2]: the start distances of agents 0 and 1 differ (1 and 3)");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[2, 2]]}", "[2, 2], [1, 1]]}"),
                  "area cell [1, 1] is listed twice");
    rejected_with(Cert(base).replace_in(
                      "\"node\": 0,", "\"area\": [[1, 1], [2, 1], [1, 2], [2, 2]]", "\"area\": []"),
                  "\"area\" has no cells");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "\"a2\": 1", "\"a2\": 1, \"tau\": 0"),
                  "the binding has an unknown key \"tau\"");
    // Barrier cells must be cells of the area.
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[[1, 1], [2, 1], [1, 2], [2, 2]]",
                                        "[[1, 1], [2, 1], [2, 2]]"),
                  "which is not vertex(1, b, tau(b))");
}

TEST_CASE("certify: mutants of the WDG heuristic with a pair tree", "[certify][cert]") {
    const Cert base = load("wdg-pair-tree.jsonl", kGrid3);
    REQUIRE(verdict(base) == "verified: optimal SOC 8");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[0, 1, 2, {\"tree\": 1}]",
                                        "[0, 1, 3, {\"tree\": 1}]"),
                  "node 0 (tree 0, line 11): \"h\" edge (0, 1) has weight 3, more than its "
                  "justification supports (tree 1 proves "
                  "6, minus c_0 = 2 and c_1 = 2, supports 2)");
    rejected_with(Cert(base).replace(2, "\"claim\": 6", "\"claim\": 7"),
                  "tree 1 (line 3) claims 7 but its verified bound is 6");
    // The pair tree's root holds a constraint the main root does not: its bound does not apply
    // there.
    rejected_with(Cert(base).replace_in("\"node\": 100,", "\"add\": []",
                                        "\"add\": [[\"vertex\", 0, [1, 0], 1]]"),
                  "refers to tree 1, whose root constraint [\"vertex\", 0, [1, 0], 1] is not among "
                  "the effective constraints of "
                  "agents 0 and 1 here");
    rejected_with(Cert(base).replace_in("\"node\": 103,", "[\"edge\", 0,", "[\"edge\", 2,"),
                  "agent 2 is not an agent of tree 1");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[0, 1, 2, {\"tree\": 1}]",
                                        "[0, 2, 2, {\"tree\": 1}]"),
                  "refers to tree 1, whose agents are not exactly these two");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "{\"tree\": 1}", "{\"tree\": 9}"),
                  "refers to tree 9, which is not defined before it");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "{\"tree\": 1}", "{}"),
                  "names no justification");
    rejected_with(Cert(base).replace_in("\"node\": 0,", "[0, 1, 2,", "[1, 0, 2,"),
                  "an \"h\" edge needs i < j");
    // A pair tree of three agents is not a pair tree.
    rejected_with(Cert(base).replace(2, "[0, 1]", "[0, 1, 2]"), "tree 1 must have two agents");
    // The pair tree after the node that uses it.
    Cert late(base);
    const std::string root = late.lines[late.line_with("\"node\": 0,")];
    late.drop(late.line_with("\"node\": 0,")).insert(2, root);
    rejected_with(late, "refers to tree 1, which is not defined before it");
}

TEST_CASE("certify: a dependent edge, and edges that are not", "[certify][cert]") {
    const Cert base = load("wdg-dependent.jsonl", kGrid3);
    REQUIRE(verdict(base) == "verified: SOC >= 7");
    rejected_with(Cert(base).replace(2, "[0, 1, 1,", "[0, 1, 2,"),
                  "\"h\" edge (0, 1) has weight 2, more than its justification supports (dependent "
                  "supports 1)");
    rejected_with(Cert(base).replace(2, "[0, 1, 1,", "[0, 2, 1,"),
                  "\"h\" edge (0, 2) has weight 1, more than its justification supports (the "
                  "agents are not dependent: they have "
                  "conflict-free paths of costs 2 and 2)");
    rejected_with(Cert(base).replace(2, "\"dependent\": true", "\"dependent\": false"),
                  "\"dependent\" must be true, not false");
    rejected_with(Cert(base)
                      .replace(0, "\"bound\": 7", "\"bound\": 8")
                      .replace(1, "\"claim\": 7", "\"claim\": 8"),
                  "claims 8 but its verified bound is 7");
}

TEST_CASE("certify: WDG below the root with pair trees on the node's constraints",
          "[certify][cert]") {
    const Cert base = load("wdg-deep.jsonl", kGrid3);
    REQUIRE(verdict(base) == "verified: optimal SOC 8");
    rejected_with(Cert(base).replace_in("\"node\": 1,", "[0, 1, 1, {\"tree\": 2}]",
                                        "[0, 1, 2, {\"tree\": 2}]"),
                  "(tree 2 proves 6, minus c_0 = 3 and c_1 = 2, supports 1)");
    // Tree 2's root constraint is node 1's, not node 2's.
    rejected_with(Cert(base).replace_in("\"node\": 2,", "{\"tree\": 3, \"dependent\": true}",
                                        "{\"tree\": 2}"),
                  "node 2 (tree 0, line 13): \"h\" edge (0, 1) refers to tree 2, whose root "
                  "constraint [\"vertex\", 0, [1, 0], 1] "
                  "is not among the effective constraints");
    // Two pair trees that justify each other (both defined before their nodes).
    Cert cyc(base);
    const std::string tree3 = cyc.lines[cyc.line_with("{\"tree\": 3,")];
    cyc.drop(cyc.line_with("{\"tree\": 3,")).insert(cyc.line_with("{\"tree\": 2,") + 1, tree3);
    cyc.replace_in("\"node\": 20,", "\"add\"", "\"h\": [[0, 1, 1, {\"tree\": 3}]], \"add\"");
    cyc.replace_in("\"node\": 30,", "\"add\"", "\"h\": [[0, 1, 1, {\"tree\": 2}]], \"add\"");
    rejected_with(cyc, "justify heuristics with each other's bounds (a cycle of tree references)");
}

TEST_CASE("certify: the other head-on rules, written here", "[certify][cert]") {
    // On the 2x3 swap; the bounds are computed by hand (see each child).
    auto tree = [](const std::string& claim, const std::string& split,
                   std::vector<std::string> children) {
        std::vector<std::string> r{
            "{\"tree\": 0, \"agents\": [0, 1], \"claim\": " + claim + "}",
            "{\"node\": 0, \"tree\": 0, \"parent\": null, \"add\": [], \"split\": " + split + "}"};
        for (std::size_t i = 0; i < children.size(); ++i)
            r.push_back("{\"node\": " + std::to_string(i + 1) +
                        ", \"tree\": 0, \"parent\": 0, \"add\": " + children[i] + "}");
        return r;
    };
    const std::string lb5 = "{\"kind\": \"lower_bound\", \"bound\": 5}";
    // Lemma 3: children cost 4+2, 3+4, 2+3.
    Cert semi_vertex =
        written(kSwap, lb5,
                tree("5",
                     "{\"rule\": \"semi_head_on_vertex\", \"binding\": {\"ai\": 0, \"aj\": 1, "
                     "\"v\": [1, 0], \"t\": 1, "
                     "\"v_pre\": [0, 0]}, \"children\": [1, 2, 3]}",
                     {"[[\"vertex\", 0, [1, 0], 1], [\"edge\", 0, [0, 0], [1, 0], 2]]",
                      "[[\"vertex\", 0, [1, 0], 1], [\"edge\", 1, [1, 0], [0, 0], 2], [\"vertex\", "
                      "1, [1, 0], 2]]",
                      "[[\"vertex\", 1, [1, 0], 1]]"}));
    auto r = ctest::run(semi_vertex);
    CHECK(r.summary() == "verified: SOC >= 5");
    CHECK(r.bound == 5);
    rejected_with(Cert(semi_vertex)
                      .replace_in("\"node\": 3,", "[[\"vertex\", 1, [1, 0], 1]]",
                                  "[[\"vertex\", 1, [1, 0], 2]]"),
                  "the third child (node 3) adds");
    // Lemma 2: children cost 4+2 and 2+3.
    Cert head_edge =
        written(kSwap, lb5,
                tree("5",
                     "{\"rule\": \"head_on_edge\", \"binding\": {\"ai\": 0, \"aj\": 1, \"u\": [0, "
                     "0], \"v\": [1, 0], "
                     "\"t\": 1}, \"children\": [1, 2]}",
                     {"[[\"edge\", 0, [0, 0], [1, 0], 2], [\"edge\", 0, [0, 0], [1, 0], 1]]",
                      "[[\"edge\", 1, [1, 0], [0, 0], 1], [\"edge\", 1, [1, 0], [0, 0], 2]]"}));
    r = ctest::run(head_edge);
    CHECK(r.summary() == "verified: SOC >= 5");
    CHECK(r.bound == 5);
    rejected_with(
        Cert(head_edge).replace_in("\"node\": 2,", ", [\"edge\", 1, [1, 0], [0, 0], 2]", ""),
        "the second child (node 2) adds");
    // Lemma 1: children cost 4+2 and 2+2.
    Cert semi_edge = written(kSwap, "{\"kind\": \"lower_bound\", \"bound\": 4}",
                             tree("4",
                                  "{\"rule\": \"semi_head_on_edge\", \"binding\": {\"ai\": 0, "
                                  "\"aj\": 1, \"u\": [1, 0], \"v\": [2, 0], "
                                  "\"t\": 2}, \"children\": [1, 2]}",
                                  {"[[\"edge\", 0, [1, 0], [2, 0], 2], [\"vertex\", 0, [1, 0], 2]]",
                                   "[[\"edge\", 1, [2, 0], [1, 0], 2]]"}));
    r = ctest::run(semi_edge);
    CHECK(r.summary() == "verified: SOC >= 4");
    CHECK(r.bound == 4);
    rejected_with(Cert(semi_edge).replace_in("\"node\": 1,", "[\"vertex\", 0, [1, 0], 2]",
                                             "[\"vertex\", 0, [2, 0], 2]"),
                  "the first child (node 1) adds");
}

TEST_CASE("certify: unreadable certificates are input errors, with their line", "[certify][cert]") {
    const Cert base = load("swap-cbs.jsonl", kSwap);
    auto error_of = [&](const std::string& text) {
        return vtest::input_error([&] {
            mapfv::cert::certify(text, "c.jsonl", kSwap.map(), "swap.map", kSwap.scen(),
                                 "swap.scen", 2);
        });
    };
    Cert c(base);
    c.lines[3] = "{\"node\": 1, ";
    CHECK_THAT(error_of(c.text()), Catch::StartsWith("c.jsonl:4: not JSON: "));
    CHECK(error_of(base.text() + "\n") ==
          "c.jsonl:11: an empty line (every line is one JSON value)");
    Cert big(base);
    big.replace_in("\"node\": 3,", "[1, 0], 2]", "[1, 0], 1e400]");
    CHECK(error_of(big.text()) == "c.jsonl:5: not JSON: number overflow parsing '1e400'");
    std::string crlf = base.text();
    crlf.insert(crlf.find('\n'), "\r");
    CHECK(error_of(crlf) == "c.jsonl:1: a CR line end (certificates use LF line ends)");
    CHECK(error_of("\xEF\xBB\xBF" + base.text()) ==
          "c.jsonl:1: starts with a byte order mark (certificates are UTF-8 without one)");
    CHECK(error_of(base.text().substr(0, base.text().size() - 1)) ==
          "no error");  // no final line break: fine
    // An empty certificate is readable and proves nothing.
    CHECK(mapfv::cert::certify("", "c.jsonl", kSwap.map(), "swap.map", kSwap.scen(), "swap.scen", 2)
              .summary() == "rejected: the certificate is empty (no header)");
    // Odd but well-formed JSON: rejections.
    for (const char* line :
         {"[]", "null", "5", "\"x\"", "{}", "{\"node\": []}", "{\"tree\": null}", "{\"end\": 3}"}) {
        Cert d(base);
        d.lines[2] = line;
        const std::string v = verdict(d);
        INFO(line << " -> " << v);
        CHECK(v.rfind("rejected: line 3: ", 0) == 0);
    }
}

TEST_CASE("certify: absurd work is refused, not run", "[certify][cert]") {
    // A length_min far in the future makes the cost search visit every (cell, time).
    const Cert c = written(
        kSwap, "{\"kind\": \"lower_bound\", \"bound\": 4}",
        {"{\"tree\": 0, \"agents\": [0, 1], \"claim\": 4}",
         "{\"node\": 0, \"tree\": 0, \"parent\": null, \"add\": [], \"split\": {\"rule\": "
         "\"target\", "
         "\"binding\": {\"ai\": 0, \"aj\": 1, \"t\": 200000}, \"children\": [1, 2]}}",
         "{\"node\": 1, \"tree\": 0, \"parent\": 0, \"add\": [[\"length_min\", 1, 200000]]}",
         "{\"node\": 2, \"tree\": 0, \"parent\": 0, \"add\": [[\"length_max\", 1, 200000]]}"});
    mapfv::cert::CertifyOptions small;
    small.max_work_per_search = 100'000;
    CHECK_THAT(verdict(c, small),
               Catch::Contains(
                   "node 1 (tree 0, line 4): refused: the cost search of agent 1 needs more than "
                   "100000 work units (the per-search limit)"));
    mapfv::cert::CertifyOptions total;
    total.max_work = 10;
    CHECK_THAT(verdict(load("corridor.jsonl", kCorridor), total),
               Catch::Contains("refused: the check needs more than 10 work units in total"));
    // The same tree with the default limits: the length_min child's cost is 200,002;
    // both children are true, the claim holds.
    CHECK(verdict(c) == "verified: SOC >= 4");
}
