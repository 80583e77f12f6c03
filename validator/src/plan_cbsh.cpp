// CBSH2-RTC / EECBS --outputPaths files: one line per agent,
// "Agent i: (row,col)->(row,col)->...->" with (row, column) = (y, x) order.
#include <stdexcept>

#include "mapfv/input_error.hpp"
#include "plan_formats.hpp"
#include "text.hpp"
#include "tuple_reader.hpp"

namespace mapfv::detail {

Plan parse_cbsh_plan(std::string_view text, const std::string& file) {
    Plan plan;
    plan.format = PlanFormat::cbsh;
    std::vector<std::size_t> line_of;  // line_of[i]: line of agent i, 0 if not seen
    for (const Line& line : split_lines(text)) {
        std::string_view t = trim(line.text);
        if (t.empty()) continue;
        TupleReader r(t, file, line.number);
        if (!r.consume("Agent")) r.fail("expected 'Agent <i>: (row,col)->...'");
        const int agent = r.integer();
        if (agent < 0) throw InputError(file, line.number, "negative agent number");
        r.expect(":", "':' after the agent number");
        const auto a = static_cast<std::size_t>(agent);
        if (a >= line_of.size()) {
            line_of.resize(a + 1, 0);
            plan.paths.resize(a + 1);
        }
        if (line_of[a] != 0)
            throw InputError(file, line.number,
                             "a second path for agent " + std::to_string(a) +
                                 " (the first is on line " + std::to_string(line_of[a]) + ")");
        line_of[a] = line.number;
        Path& path = plan.paths[a];
        while (!r.at_end()) {
            auto [row, col] = r.tuple();
            path.push_back({col, row});  // (row, column) -> (x, y)
            if (!r.at_end()) r.expect("->", "'->' between cells");
        }
    }
    for (std::size_t a = 0; a < line_of.size(); ++a)
        if (line_of[a] == 0)
            throw InputError(file, 0,
                             "no line for agent " + std::to_string(a) + " (agents 0.." +
                                 std::to_string(line_of.size() - 1) + " appear)");
    if (plan.paths.empty()) throw InputError(file, 0, "no 'Agent <i>:' lines");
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
