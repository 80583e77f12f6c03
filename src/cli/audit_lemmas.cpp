// `hocbs audit lemmas [--spec FILE]`: checks split rules given as data (the paper's
// transcription, or the solver's own rules) by exhaustive enumeration on small grids
// (audit/lemma_check.hpp). Exit 0 every rule holds, 1 a counterexample, 2 bad input.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "audit/lemma_check.hpp"
#include "audit/rule_spec.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "core/grid.hpp"

namespace hocbs::cli {

namespace {

struct LemmaOptions {
    std::string spec;
    int horizon = 3;
    bool json = false;
};

nlohmann::json counterexample_json(const LemmaCounterexample& c, const Grid& grid) {
    auto cells = [&](const Path& p) {
        nlohmann::json out = nlohmann::json::array();
        for (Cell x : p) out.push_back({grid.point(x).x, grid.point(x).y});
        return out;
    };
    auto cell = [&](Cell x) {
        return x == kNoCell ? nlohmann::json(nullptr)
                            : nlohmann::json({grid.point(x).x, grid.point(x).y});
    };
    return {{"graph", c.graph},
            {"problem", c.problem},
            {"t", c.binding.t},
            {"u", cell(c.binding.u)},
            {"v", cell(c.binding.v)},
            {"v_pre", cell(c.binding.v_pre)},
            {"v_post", cell(c.binding.v_post)},
            {"path_a_i", cells(c.path_i)},
            {"path_a_j", cells(c.path_j)}};
}

int run_lemmas(const LemmaOptions& opt) {
    std::vector<RuleSpec> specs;
    if (opt.spec.empty()) {
        for (const SplitRule* r : solver_split_rules())
            specs.push_back({*r, r->safe ? "holds" : "fails"});
    } else {
        specs = read_rule_specs(opt.spec);
    }
    if (specs.empty()) {
        std::cout << "FAILED: no rule was checked: " << opt.spec << " lists none\n";
        return kExitFailure;
    }
    const std::vector<LemmaGraph> graphs = default_lemma_graphs();
    bool all_hold = true;
    nlohmann::json report = nlohmann::json::array();
    for (const RuleSpec& spec : specs) {
        const LemmaVerdict v = check_split_rule(spec.rule, graphs, opt.horizon);
        all_hold = all_hold && v.holds;
        const Grid* grid = nullptr;
        if (v.counterexample)
            for (const LemmaGraph& g : graphs)
                if (g.name == v.counterexample->graph) grid = &g.grid;
        if (opt.json) {
            nlohmann::json j = {{"rule", spec.rule.name},
                                {"verdict", v.holds ? "HOLDS" : "FAILS"},
                                {"expected", spec.expect},
                                {"pairs_checked", v.pairs_checked},
                                {"horizon", opt.horizon}};
            if (v.counterexample)
                j["counterexample"] = counterexample_json(*v.counterexample, *grid);
            report.push_back(j);
            continue;
        }
        std::cout << spec.rule.name << " ("
                  << (spec.rule.conflict == RuleConflict::kVertex ? "vertex" : "edge")
                  << " conflict, " << spec.rule.children.size()
                  << " children): " << (v.holds ? "HOLDS" : "FAILS");
        if (!spec.expect.empty())
            std::cout << (((spec.expect == "holds") == v.holds)
                              ? "  (as expected)"
                              : "  (UNEXPECTED: expected " + spec.expect + ")");
        std::cout << "  [" << v.pairs_checked << " path pairs, " << graphs.size()
                  << " graphs, horizon " << opt.horizon << "]\n";
        if (v.counterexample) std::cout << v.counterexample->describe(*grid);
    }
    if (opt.json) std::cout << report.dump(2) << '\n';
    return all_hold ? kExitOk : kExitFailure;
}

}  // namespace

std::pair<CLI::App*, Action> add_audit_lemmas(CLI::App* audit) {
    auto lemmas = std::make_shared<LemmaOptions>();
    CLI::App* l = audit->add_subcommand(
        "lemmas",
        "Check split rules (no solution lost, conflict excluded) exhaustively on small grids");
    l->add_option(
        "--spec", lemmas->spec,
        "Rule file (JSON, e.g. instances/lemmas/paper.json); default: the solver's own rules");
    add_whole(l, "--horizon", lemmas->horizon, "Path length in steps", {2, 4, "steps"})
        ->capture_default_str();
    l->add_flag("--json", lemmas->json, "Machine-readable report");
    return {l, [lemmas] { return run_lemmas(*lemmas); }};
}

}  // namespace hocbs::cli
