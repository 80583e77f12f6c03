// lacam / lacam2 / lacam3 / pibt2 result files: "key=value" header lines, then one
// line per timestep "t:(x0,y0),(x1,y1),...," (the lines mapf-visualizer reads).
#include <limits>

#include "mapfv/input_error.hpp"
#include "plan_formats.hpp"
#include "text.hpp"
#include "tuple_reader.hpp"

namespace mapfv::detail {

namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

bool is_timestep_line(std::string_view t) {
    std::size_t i = 0;
    while (i < t.size() && digit(t[i])) ++i;
    return i > 0 && i < t.size() && t[i] == ':';
}

std::int64_t header_int(std::string_view key, std::string_view value, const std::string& file,
                        std::size_t line) {
    auto v = parse_int64(trim(value));
    if (!v)
        throw InputError(file, line,
                         std::string(key) + "='" + excerpt(trim(value)) + "' is not an integer");
    return *v;
}

}  // namespace

Plan parse_lacam_plan(std::string_view text, const std::string& file) {
    Plan plan;
    plan.format = PlanFormat::lacam;
    std::optional<std::int64_t> agents;
    std::optional<std::size_t> agents_line;
    std::size_t next_t = 0;
    std::size_t width = 0;  // tuples per timestep line
    bool in_solution = false;
    for (const Line& line : split_lines(text)) {
        std::string_view t = trim(line.text);
        if (t.empty()) continue;
        if (is_timestep_line(t)) {
            TupleReader r(t, file, line.number);
            const std::size_t ts = static_cast<std::size_t>(r.integer());
            r.expect(":", "':'");
            if (ts != next_t)
                throw InputError(file, line.number,
                                 "expected timestep " + std::to_string(next_t) + ", found " +
                                     std::to_string(ts));
            std::size_t n = 0;
            while (!r.at_end()) {
                auto [x, y] = r.tuple();
                if (next_t == 0) plan.paths.emplace_back();
                if (n < plan.paths.size()) plan.paths[n].push_back({x, y});
                ++n;
                if (!r.at_end()) r.expect(",", "',' between positions");
            }
            if (next_t == 0) {
                width = n;
                if (agents && static_cast<std::int64_t>(n) != *agents)
                    throw InputError(file, line.number,
                                     "timestep 0 lists " + std::to_string(n) +
                                         " positions but agents=" + std::to_string(*agents) +
                                         " (line " + std::to_string(*agents_line) + ")");
            } else if (n != width) {
                throw InputError(file, line.number,
                                 "timestep " + std::to_string(ts) + " lists " + std::to_string(n) +
                                     " positions but timestep 0 lists " + std::to_string(width));
            }
            ++next_t;
            in_solution = true;
            continue;
        }
        if (in_solution)
            throw InputError(file, line.number,
                             "expected a timestep line 't:(x,y),...', found '" + excerpt(t) + "'");
        const std::size_t eq = t.find('=');
        if (eq == std::string_view::npos) continue;  // free text (e.g. a planner message)
        const std::string_view key = trim(t.substr(0, eq)), value = t.substr(eq + 1);
        if (key == "agents") {
            agents = header_int(key, value, file, line.number);
            agents_line = line.number;
        } else if (key == "solved") {
            plan.status = header_int(key, value, file, line.number) != 0 ? "solved" : "unsolved";
        } else if (key == "soc") {
            plan.soc = header_int(key, value, file, line.number);
        } else if (key == "makespan") {
            plan.makespan = header_int(key, value, file, line.number);
        }
    }
    if (!in_solution && plan.status != "unsolved")
        throw InputError(file, 0,
                         "no timestep lines 't:(x,y),...' (an unsolved instance needs solved=0; a "
                         "short log has no solution)");
    return plan;
}

std::string write_lacam_plan(const Plan& plan, const WriteOptions& options) {
    auto [soc, makespan] = soc_and_makespan_to_last_cells(plan);
    std::size_t length = 0;
    for (const Path& p : plan.paths) length = std::max(length, p.size());
    auto cells = [](std::string& out, const std::vector<Cell>& v) {
        for (Cell c : v) {
            out += to_string(c);
            out += ',';
        }
    };
    std::vector<Cell> starts = options.starts, goals = options.goals;
    for (const Path& p : plan.paths) {
        if (p.empty()) throw std::invalid_argument("write_plan(lacam): an empty path");
        if (options.starts.empty()) starts.push_back(p.front());
        if (options.goals.empty()) goals.push_back(p.back());
    }
    std::string out =
        "agents=" + std::to_string(plan.paths.size()) + "\nmap_file=" + options.map_file +
        "\nsolver=" + options.solver + "\nsolved=" + (plan.paths.empty() ? "0" : "1") +
        "\nsoc=" + std::to_string(plan.soc.value_or(soc)) +
        "\nmakespan=" + std::to_string(plan.makespan.value_or(makespan)) + "\ncomp_time=0\nstarts=";
    cells(out, starts);
    out += "\ngoals=";
    cells(out, goals);
    out += "\nsolution=\n";
    out.reserve(out.size() + length * plan.paths.size() * 10);
    for (std::size_t t = 0; t < length; ++t) {
        out += std::to_string(t);
        out += ':';
        for (const Path& p : plan.paths) {
            const Cell c = position_at(p, t);
            out += '(';
            out += std::to_string(c.x);
            out += ',';
            out += std::to_string(c.y);
            out += "),";
        }
        out += '\n';
    }
    return out;
}

}  // namespace mapfv::detail
