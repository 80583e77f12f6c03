// The variant table: names <-> configurations.
#include "ct/solver_config.hpp"

#include <algorithm>
#include <charconv>

namespace hocbs {

std::string SolverConfig::name() const {
    std::string base;
    switch (heuristic) {
        case Heuristic::kNone:
            base = prioritize_conflicts ? "ICBS" : "CBS";
            break;
        case Heuristic::kCG:
            base = "CG";
            break;
        case Heuristic::kDG:
            base = "DG";
            break;
        case Heuristic::kWDG:
            base = "WDG";
            break;
    }
    std::string suffix;
    if (head_on) suffix += 'h';
    if (rectangle) suffix += 'r';
    if (corridor) suffix += 'c';
    if (target) suffix += 't';
    std::string out = suffix.empty() ? base : base + "+" + suffix;
    if (bypass != prioritize_conflicts) out += bypass ? "!bp" : "!no-bp";
    if (!interleaved_open) out += "!one-order";
    if (earliest_conflict_first) out += "!earliest";
    if (rectangle && rectangle_late_entrances && unsafe != UnsafeSplit::kRectangleUnguarded)
        out += "!rect-late";
    if (rectangle && rectangle_cardinal_only) out += "!rect-cardinal";
    if (rectangle && generalised_rectangle) out += "!gr";
    if (rectangle && !box_rectangles) out += "!no-box";
    if (!count_conflict_pairs) out += "!count-conflicts";
    if (corridor && !pseudo_corridor) out += "!no-pseudo";
    if (!feasibility_test) out += "!no-feasibility";
    if (head_on && (corridor || target) && !reasoning_first) out += "!headon-first";
    if (head_on && head_on_identification == HeadOnIdentification::kFull) out += "!full-id";
    if (heuristic == Heuristic::kWDG && wdg_pair_node_limit != SolverConfig{}.wdg_pair_node_limit)
        out += "!pair-nodes=" + std::to_string(wdg_pair_node_limit);
    switch (unsafe) {
        case UnsafeSplit::kNone:
            break;
        case UnsafeSplit::kHeadOnVertexAsPrinted:
            out += "!unsafe:lemma4-as-printed";
            break;
        case UnsafeSplit::kVertexWithoutAdditionalNodes:
            out += "!unsafe:no-additional-nodes";
            break;
        case UnsafeSplit::kDroppedConstraint:
            out += "!unsafe:dropped-constraint";
            break;
        case UnsafeSplit::kRectangleUnguarded:
            out += "!unsafe:rectangle-unguarded";
            break;
    }
    return out;
}

std::optional<SolverConfig> config_from_name(std::string_view name, std::string* why) {
    auto reject = [why](std::string reason) -> std::optional<SolverConfig> {
        if (why) *why = std::move(reason);
        return std::nullopt;
    };
    SolverConfig config;
    std::vector<std::string_view> tags;
    while (true) {
        const auto bang = name.rfind('!');
        if (bang == std::string_view::npos) break;
        tags.push_back(name.substr(bang + 1));
        name = name.substr(0, bang);
    }
    std::reverse(tags.begin(), tags.end());
    const auto plus = name.find('+');
    const std::string_view base = name.substr(0, plus);
    if (base == "CBS") {
    } else if (base == "ICBS") {
        config.prioritize_conflicts = true;
    } else if (base == "CG" || base == "DG" || base == "WDG") {
        config.prioritize_conflicts = true;
        config.heuristic = base == "CG"   ? Heuristic::kCG
                           : base == "DG" ? Heuristic::kDG
                                          : Heuristic::kWDG;
    } else {
        return reject("the base '" + std::string(base) + "' is none of CBS, ICBS, CG, DG, WDG");
    }
    if (plus != std::string_view::npos) {
        const std::string_view suffix = name.substr(plus + 1);
        if (suffix.empty()) return reject("nothing after '+' (the suffix letters are h, r, c, t)");
        for (char c : suffix) {
            bool* flag = c == 'h'   ? &config.head_on
                         : c == 'r' ? &config.rectangle
                         : c == 'c' ? &config.corridor
                         : c == 't' ? &config.target
                                    : nullptr;
            if (!flag)
                return reject("the suffix letter '" + std::string(1, c) +
                              "' is none of h, r, c, t");
            if (*flag)
                return reject("the suffix letter '" + std::string(1, c) + "' is given twice");
            *flag = true;
        }
        // The reasoning modules need the MDD classification of ICBS.
        if (!config.prioritize_conflicts)
            return reject("CBS has no conflict classification for '+" + std::string(suffix) +
                          "' (use ICBS+" + std::string(suffix) + ")");
    }
    config.bypass = config.prioritize_conflicts;
    config.reasoning_first = config.head_on && (config.corridor || config.target);
    for (std::string_view tag : tags) {
        auto needs = [&](const char* what) {
            return reject("the tag '!" + std::string(tag) + "' needs " + what);
        };
        if (tag == "no-bp") {
            if (!config.prioritize_conflicts)
                return needs("a base with bypass (ICBS, CG, DG, WDG)");
            config.bypass = false;
        } else if (tag == "bp") {
            if (config.prioritize_conflicts)
                return needs("CBS (the other bases have bypass already)");
            config.bypass = true;
        } else if (tag == "one-order") {
            config.interleaved_open = false;
        } else if (tag == "earliest") {
            config.earliest_conflict_first = true;
        } else if (tag == "rect-late") {
            if (!config.rectangle) return needs("+r");
            config.rectangle_late_entrances = true;
        } else if (tag == "rect-cardinal") {
            if (!config.rectangle) return needs("+r");
            config.rectangle_cardinal_only = true;
        } else if (tag == "gr") {
            if (!config.rectangle) return needs("+r");
            config.generalised_rectangle = true;
        } else if (tag == "no-box") {
            if (!config.rectangle) return needs("+r");
            config.box_rectangles = false;
        } else if (tag == "count-conflicts") {
            config.count_conflict_pairs = false;
        } else if (tag == "headon-first") {
            if (!config.reasoning_first) return needs("+h with +c or +t");
            config.reasoning_first = false;
        } else if (tag == "no-pseudo") {
            if (!config.corridor) return needs("+c");
            config.pseudo_corridor = false;
        } else if (tag == "no-feasibility") {
            config.feasibility_test = false;
        } else if (tag.starts_with("pair-nodes=")) {
            if (config.heuristic != Heuristic::kWDG) return needs("WDG");
            const std::string_view digits = tag.substr(std::string_view("pair-nodes=").size());
            int n = 0;
            const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
            if (ec != std::errc() || end != digits.data() + digits.size() || n < 1)
                return reject("the tag '!" + std::string(tag) +
                              "' needs a whole number of nodes from 1");
            config.wdg_pair_node_limit = n;
        } else if (tag == "full-id") {
            if (!config.head_on) return needs("+h");
            config.head_on_identification = HeadOnIdentification::kFull;
        } else if (tag == "unsafe:lemma4-as-printed") {
            if (!config.head_on) return needs("+h");
            config.unsafe = UnsafeSplit::kHeadOnVertexAsPrinted;
        } else if (tag == "unsafe:no-additional-nodes") {
            if (!config.head_on) return needs("+h");
            config.unsafe = UnsafeSplit::kVertexWithoutAdditionalNodes;
        } else if (tag == "unsafe:rectangle-unguarded") {
            if (!config.rectangle) return needs("+r");
            config.unsafe = UnsafeSplit::kRectangleUnguarded;
            config.rectangle_late_entrances = true;  // what the guard is about
        } else if (tag == "unsafe:dropped-constraint") {
            config.unsafe = UnsafeSplit::kDroppedConstraint;
        } else {
            return reject(
                "unknown tag '!" + std::string(tag) +
                "' (tags: !no-bp, !bp, !one-order, !earliest, !rect-late, !rect-cardinal, !gr, "
                "!no-box, !count-conflicts, !headon-first, "
                "!no-pseudo, !no-feasibility, !pair-nodes=N, !full-id, !unsafe:...)");
        }
    }
    if (!config.box_rectangles && !config.generalised_rectangle)
        return reject("the tag '!no-box' needs !gr (rectangle reasoning by GR alone)");
    return config;
}

const std::vector<std::string>& variant_names() {
    static const std::vector<std::string> names = {
        "CBS",   "ICBS",  "ICBS+h", "ICBS+r", "ICBS+c",  "ICBS+t",  "CG",
        "CG+h",  "CG+r",  "CG+hr",  "DG",     "DG+h",    "WDG",     "WDG+h",
        "WDG+r", "WDG+c", "WDG+t",  "WDG+hr", "WDG+rct", "WDG+hrct"};
    return names;
}

// The best measured (docs/RESULTS.md): on movingai-100, 88 of 100 with WDG+rct at
// 4b8ce86 (WDG 79, WDG+r 78), 93 with WDG+hrct at 7c1dd58 (CBSH2-RTC 87 side by side);
// generalised rectangles ("!gr") leave movingai-100 as it is (93 and 93, CT nodes
// 1.004x) and take a 65-instance sample of the wide suite from 52 to 54 solved at
// 20 s, CT nodes 0.73x; side by side at 2ff94d6, 95 of movingai-100 at 10 s against
// CBSH2-RTC's 87, CT nodes 0.953x.
std::string default_variant() { return "WDG+hrct!gr"; }

}  // namespace hocbs
