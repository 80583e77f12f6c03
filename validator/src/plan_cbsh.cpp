// CBSH2-RTC / EECBS --outputPaths files: one line per agent,
// "Agent i: (row,col)->(row,col)->...->" with (row, column) = (y, x) order.
#include <map>
#include <stdexcept>
#include <utility>

#include "mapfv/input_error.hpp"
#include "plan_formats.hpp"
#include "text.hpp"
#include "tuple_reader.hpp"

namespace mapfv::detail {

Plan parse_cbsh_plan(std::string_view text, const std::string& file) {
    Plan plan;
    plan.format = PlanFormat::cbsh;
    // agent -> (its line, its path). A map, not a vector indexed by agent number: a
    // single line "Agent 2147483647:" must not allocate 2^31 paths (found by fuzzing,
    // fuzz/regressions/plan_cbsh/huge-agent-number).
    std::map<std::size_t, std::pair<std::size_t, Path>> agents;
    for (const Line& line : split_lines(text)) {
        std::string_view t = trim(line.text);
        if (t.empty()) continue;
        TupleReader r(t, file, line.number);
        if (!r.consume("Agent")) r.fail("expected 'Agent <i>: (row,col)->...'");
        const int agent = r.integer();
        if (agent < 0) throw InputError(file, line.number, "negative agent number");
        r.expect(":", "':' after the agent number");
        const auto a = static_cast<std::size_t>(agent);
        const auto [it, fresh] = agents.try_emplace(a, line.number, Path{});
        if (!fresh)
            throw InputError(file, line.number,
                             "a second path for agent " + std::to_string(a) +
                                 " (the first is on line " + std::to_string(it->second.first) +
                                 ")");
        Path& path = it->second.second;
        while (!r.at_end()) {
            auto [row, col] = r.tuple();
            path.push_back({col, row});  // (row, column) -> (x, y)
            if (!r.at_end()) r.expect("->", "'->' between cells");
        }
    }
    if (agents.empty()) throw InputError(file, 0, "no 'Agent <i>:' lines");
    // The first missing number is at most agents.size(), so this loop is short.
    const std::size_t last = agents.rbegin()->first;
    for (std::size_t a = 0; a <= last; ++a)
        if (agents.count(a) == 0)
            throw InputError(file, 0,
                             "no line for agent " + std::to_string(a) + " (agents 0.." +
                                 std::to_string(last) + " appear)");
    for (auto& [a, entry] : agents) plan.paths.push_back(std::move(entry.second));
    return plan;
}

std::string write_cbsh_plan(const Plan& plan) {
    std::string out;
    for (std::size_t i = 0; i < plan.paths.size(); ++i) {
        if (plan.paths[i].empty())
            throw std::invalid_argument("write_plan(cbsh): agent " + std::to_string(i) +
                                        " has an empty path");
        out += "Agent " + std::to_string(i) + ": ";
        for (Cell c : trim_trailing_waits(plan.paths[i])) {
            out += to_string(Cell{c.y, c.x});  // (row, column)
            out += "->";
        }
        out += '\n';
    }
    return out;
}

}  // namespace mapfv::detail
