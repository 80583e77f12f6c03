// JSON split-rule specifications.
#include "audit/rule_spec.hpp"

#include <nlohmann/json.hpp>

#include "cbs/split_rules.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "reasoning/head_on.hpp"

namespace hocbs {

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\n");
    const auto e = s.find_last_not_of(" \t\n");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

ConstraintPattern parse_pattern(const std::string& text, const std::string& where,
                                const std::string& file) {
    const std::string s = trim(text);
    auto fail = [&](const std::string& why) {
        throw InputError(file, 0, where + ": " + why + " in '" + s + "'");
    };
    if (s.size() < 2 || s.front() != '<' || s.back() != '>')
        fail("a constraint is written <agent, cell, time> or <agent, cell, cell, time>");
    std::vector<std::string> fields;
    std::string field;
    for (char c : s.substr(1, s.size() - 2)) {
        if (c == ',') {
            fields.push_back(trim(field));
            field.clear();
        } else {
            field += c;
        }
    }
    fields.push_back(trim(field));
    if (fields.size() != 3 && fields.size() != 4)
        fail("expected 3 fields (vertex) or 4 fields (edge), found " +
             std::to_string(fields.size()));
    ConstraintPattern p;
    p.kind = fields.size() == 3 ? ConstraintKind::kVertex : ConstraintKind::kEdge;
    if (fields[0] == "a_i")
        p.agent = AgentSymbol::kAi;
    else if (fields[0] == "a_j")
        p.agent = AgentSymbol::kAj;
    else
        fail("unknown agent '" + fields[0] + "' (expected a_i or a_j)");
    auto cell = [&](const std::string& f) {
        if (f == "u") return CellSymbol::kU;
        if (f == "v") return CellSymbol::kV;
        if (f == "v_pre") return CellSymbol::kVPre;
        if (f == "v_post") return CellSymbol::kVPost;
        fail("unknown cell '" + f + "' (expected u, v, v_pre or v_post)");
        return CellSymbol::kV;
    };
    p.at = cell(fields[1]);
    p.to = p.kind == ConstraintKind::kEdge ? cell(fields[2]) : p.at;
    const std::string& time = fields.back();
    if (time == "t")
        p.dt = 0;
    else if (time == "t+1" || time == "t + 1")
        p.dt = 1;
    else
        fail("unknown time '" + time + "' (expected t or t+1)");
    return p;
}

}  // namespace

std::string to_paper_notation(const ConstraintPattern& p) {
    std::string out =
        std::string("<") + (p.agent == AgentSymbol::kAi ? "a_i" : "a_j") + ", " + to_string(p.at);
    if (p.kind == ConstraintKind::kEdge) out += std::string(", ") + to_string(p.to);
    return out + (p.dt == 0 ? ", t>" : ", t+1>");
}

std::vector<RuleSpec> parse_rule_specs(const std::string& text, const std::string& file) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(file, 0, std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object() || !doc.contains("rules") || !doc["rules"].is_array())
        throw InputError(file, 0, "expected an object with a \"rules\" array");
    std::vector<RuleSpec> out;
    for (std::size_t r = 0; r < doc["rules"].size(); ++r) {
        const nlohmann::json& j = doc["rules"][r];
        const std::string where0 = "rule " + std::to_string(r + 1);
        if (!j.is_object() || !j.contains("name") || !j["name"].is_string())
            throw InputError(file, 0, where0 + ": needs a \"name\" string");
        RuleSpec spec;
        spec.rule.name = j["name"].get<std::string>();
        const std::string where = "rule '" + spec.rule.name + "'";
        const std::string conflict = j.value("conflict", "");
        if (conflict == "vertex")
            spec.rule.conflict = RuleConflict::kVertex;
        else if (conflict == "edge")
            spec.rule.conflict = RuleConflict::kEdge;
        else
            throw InputError(file, 0, where + ": \"conflict\" must be \"vertex\" or \"edge\"");
        spec.rule.source = j.value("source", "");
        spec.expect = j.value("expect", "");
        if (spec.expect != "" && spec.expect != "holds" && spec.expect != "fails")
            throw InputError(file, 0, where + ": \"expect\" must be \"holds\" or \"fails\"");
        if (!j.contains("children") || !j["children"].is_array() || j["children"].empty())
            throw InputError(file, 0, where + ": needs a non-empty \"children\" array");
        for (std::size_t c = 0; c < j["children"].size(); ++c) {
            const nlohmann::json& child = j["children"][c];
            const std::string cw = where + ", child " + std::to_string(c + 1);
            if (!child.is_array())
                throw InputError(file, 0, cw + ": a child is an array of constraints");
            std::vector<ConstraintPattern> patterns;
            for (std::size_t k = 0; k < child.size(); ++k) {
                if (!child[k].is_string())
                    throw InputError(
                        file, 0, cw + ", constraint " + std::to_string(k + 1) + ": not a string");
                const ConstraintPattern p =
                    parse_pattern(child[k].get<std::string>(),
                                  cw + ", constraint " + std::to_string(k + 1), file);
                if (spec.rule.conflict == RuleConflict::kEdge &&
                    (p.at == CellSymbol::kVPre || p.at == CellSymbol::kVPost ||
                     p.to == CellSymbol::kVPre || p.to == CellSymbol::kVPost))
                    throw InputError(file, 0,
                                     cw + ", constraint " + std::to_string(k + 1) +
                                         ": v_pre/v_post exist only for vertex conflicts");
                patterns.push_back(p);
            }
            spec.rule.children.push_back(std::move(patterns));
        }
        out.push_back(std::move(spec));
    }
    return out;
}

std::vector<RuleSpec> read_rule_specs(const std::string& path) {
    return parse_rule_specs(read_file(path), path);
}

std::vector<const SplitRule*> solver_split_rules() {
    // The pattern rules of the registry (the reasoning rules have no patterns: their
    // children depend on the map and the node, and tests/properties audits them).
    std::vector<const SplitRule*> out;
    for (const SplitRule* r : all_split_rules())
        if (!r->children.empty()) out.push_back(r);
    return out;
}

}  // namespace hocbs
