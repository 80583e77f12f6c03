// The instance linter (lint.hpp): the map through the reader, the scenario row by row
// (every row, every problem), then what only the whole instance shows: connectivity,
// reachability and feasibility.
#include "audit/lint.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <unordered_map>

#include "core/distance_table.hpp"
#include "core/feasibility.hpp"
#include "io/input_error.hpp"

namespace hocbs::audit {

const char* to_string(Severity s) {
    switch (s) {
        case Severity::kError:
            return "error";
        case Severity::kWarning:
            return "warning";
        case Severity::kInfo:
            return "info";
    }
    return "?";
}

bool LintReport::clean() const { return errors() == 0 && !unreadable; }
int LintReport::errors() const {
    return static_cast<int>(
        std::count_if(findings.begin(), findings.end(),
                      [](const LintFinding& f) { return f.severity == Severity::kError; }));
}
int LintReport::warnings() const {
    return static_cast<int>(
        std::count_if(findings.begin(), findings.end(),
                      [](const LintFinding& f) { return f.severity == Severity::kWarning; }));
}

namespace {

std::vector<std::pair<std::string_view, int>> numbered_lines(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::vector<std::pair<std::string_view, int>> out;
    std::size_t begin = 0;
    int n = 1;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        out.emplace_back(line, n++);
        begin = end + 1;
    }
    return out;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> fields_of(std::string_view line) {
    std::vector<std::string_view> f;
    std::size_t b = 0;
    while (true) {
        const std::size_t e = line.find('\t', b);
        f.push_back(trim(line.substr(b, e == std::string_view::npos ? e : e - b)));
        if (e == std::string_view::npos) break;
        b = e + 1;
    }
    while (!f.empty() && f.back().empty()) f.pop_back();
    if (f.size() == 9) return f;
    f.clear();
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t s = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > s) f.push_back(line.substr(s, i - s));
    }
    return f;
}

std::optional<long long> integer(std::string_view s) {
    long long v = 0;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || v < INT32_MIN || v > INT32_MAX)
        return std::nullopt;
    return v;
}

std::string xy(long long x, long long y) {
    return "(" + std::to_string(x) + "," + std::to_string(y) + ")";
}
std::string xy(const Grid& g, Cell c) { return xy(g.point(c).x, g.point(c).y); }

// 4-connected components of the free cells: a label per cell (-1 if blocked).
std::vector<int> components(const Grid& grid, int& count) {
    std::vector<int> label(static_cast<std::size_t>(grid.num_cells()), -1);
    std::vector<Cell> stack;
    count = 0;
    for (Cell c = 0; c < grid.num_cells(); ++c) {
        if (!grid.is_free(c) || label[c] >= 0) continue;
        label[c] = count;
        stack.push_back(c);
        while (!stack.empty()) {
            const Cell u = stack.back();
            stack.pop_back();
            for (Cell v : grid.neighbours(u))
                if (label[v] < 0) {
                    label[v] = count;
                    stack.push_back(v);
                }
        }
        ++count;
    }
    return label;
}

}  // namespace

LintReport lint_instance(const std::string& map_path, const std::string& scen_path,
                         const LintOptions& options) {
    LintReport report;
    auto add = [&](Severity s, const std::string& file, int line, std::string code,
                   std::string message, std::vector<int> agents = {}) {
        report.findings.push_back(
            {s, file, line, std::move(code), std::move(message), std::move(agents)});
    };
    // The map: the reader's verdict (it stops at its first error: nothing else can be
    // checked without a grid).
    std::string map_text, scen_text;
    try {
        map_text = read_file(map_path);
    } catch (const InputError& e) {
        report.unreadable = true;
        add(Severity::kError, map_path, e.line(), "unreadable", e.message());
    }
    try {
        scen_text = read_file(scen_path);
    } catch (const InputError& e) {
        report.unreadable = true;
        add(Severity::kError, scen_path, e.line(), "unreadable", e.message());
    }
    if (report.unreadable) return report;
    Grid grid;
    try {
        grid = parse_map(map_text, map_path, options.map);
    } catch (const InputError& e) {
        add(Severity::kError, map_path, e.line(), "map", e.message());
        return report;
    }
    LintStats& st = report.stats;
    st.width = grid.width();
    st.height = grid.height();
    st.cells = grid.num_cells();
    st.free_cells = grid.num_free();
    st.obstacle_ratio =
        st.cells > 0 ? 1.0 - static_cast<double>(st.free_cells) / static_cast<double>(st.cells) : 0;
    const std::vector<int> label = components(grid, st.components);
    if (st.free_cells == 0)
        add(Severity::kError, map_path, 0, "no-free-cell", "the map has no free cell");

    // The scenario, row by row.
    const auto lines = numbered_lines(scen_text);
    std::size_t i = 0;
    while (i < lines.size() && trim(lines[i].first).empty()) ++i;
    if (i == lines.size()) {
        add(Severity::kError, scen_path, 1, "scen-empty", "empty file: expected 'version 1'");
        return report;
    }
    {
        const auto words = fields_of(lines[i].first);
        std::string key = words.empty() ? "" : std::string(words[0]);
        std::transform(key.begin(), key.end(), key.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        if (words.size() != 2 || key != "version" || (words[1] != "1" && words[1] != "1.0"))
            add(Severity::kError, scen_path, lines[i].second, "scen-version",
                "expected 'version 1' as the first line, got '" +
                    std::string(trim(lines[i].first)).substr(0, 40) + "'");
        ++i;
    }
    const std::string map_name = std::filesystem::path(map_path).filename().string();
    struct Row {
        int line;
        Cell start = kNoCell, goal = kNoCell;
        bool usable = false;
    };
    std::vector<Row> rows;
    std::map<std::string, int> seen_rows;  // the row's text -> its first line
    bool name_reported = false;
    for (; i < lines.size(); ++i) {
        const auto [text, line] = lines[i];
        if (trim(text).empty()) continue;
        Row row{line};
        const int agent = static_cast<int>(rows.size());
        const auto f = fields_of(text);
        if (f.size() != 9) {
            add(Severity::kError, scen_path, line, "scen-fields",
                "expected 9 tab-separated fields, found " + std::to_string(f.size()), {agent});
            rows.push_back(row);
            continue;
        }
        if (auto [it, fresh] = seen_rows.emplace(std::string(trim(text)), line); !fresh)
            add(Severity::kWarning, scen_path, line, "duplicate-row",
                "the same row as line " + std::to_string(it->second), {agent});
        std::optional<long long> v[9];
        bool numbers_ok = true;
        static constexpr const char* kNames[9] = {"bucket",     "map",     "map width",
                                                  "map height", "start x", "start y",
                                                  "goal x",     "goal y",  "optimal length"};
        for (int c : {0, 2, 3, 4, 5, 6, 7}) {
            v[c] = integer(f[c]);
            if (!v[c]) {
                add(Severity::kError, scen_path, line, "scen-number",
                    std::string("field ") + std::to_string(c + 1) + " (" + kNames[c] +
                        ") is not an integer: '" + std::string(f[c]).substr(0, 40) + "'",
                    {agent});
                numbers_ok = false;
            }
        }
        double length = 0;
        {
            const auto [p, ec] = std::from_chars(f[8].data(), f[8].data() + f[8].size(), length);
            if (ec != std::errc() || p != f[8].data() + f[8].size() || !std::isfinite(length)) {
                add(Severity::kError, scen_path, line, "scen-number",
                    "field 9 (optimal length) is not a number: '" +
                        std::string(f[8]).substr(0, 40) + "'",
                    {agent});
            }
        }
        if (std::string(f[1]) != map_name &&
            std::filesystem::path(std::string(f[1])).filename() != map_name && !name_reported) {
            add(Severity::kWarning, scen_path, line, "map-name",
                "the scenario names the map '" + std::string(f[1]).substr(0, 60) +
                    "', the map file is '" + map_name + "' (reported once)",
                {agent});
            name_reported = true;
        }
        if (!numbers_ok) {
            rows.push_back(row);
            continue;
        }
        if (*v[2] != grid.width() || *v[3] != grid.height())
            add(Severity::kError, scen_path, line, "map-size",
                "the row is for a " + std::to_string(*v[2]) + "x" + std::to_string(*v[3]) +
                    " map but the map is " + std::to_string(grid.width()) + "x" +
                    std::to_string(grid.height()),
                {agent});
        bool cells_ok = true;
        for (auto [what, x, y, out] :
             {std::tuple{"start", *v[4], *v[5], &row.start}, {"goal", *v[6], *v[7], &row.goal}}) {
            if (x < 0 || y < 0 || x >= grid.width() || y >= grid.height()) {
                add(Severity::kError, scen_path, line, std::string(what) + "-outside",
                    std::string(what) + " " + xy(x, y) + " is outside the " +
                        std::to_string(grid.width()) + "x" + std::to_string(grid.height()) + " map",
                    {agent});
                cells_ok = false;
                continue;
            }
            const Cell c = grid.cell(static_cast<int>(x), static_cast<int>(y));
            if (!grid.is_free(c)) {
                add(Severity::kError, scen_path, line, std::string(what) + "-blocked",
                    std::string(what) + " " + xy(x, y) + " is on an obstacle", {agent});
                cells_ok = false;
                continue;
            }
            *out = c;
        }
        row.usable = cells_ok;
        if (cells_ok && row.start == row.goal)
            add(Severity::kInfo, scen_path, line, "at-goal",
                "agent " + std::to_string(agent) + " starts at its goal " + xy(grid, row.goal),
                {agent});
        rows.push_back(row);
    }
    st.rows = static_cast<int>(rows.size());
    const int k = options.k ? *options.k : st.rows;
    // Rows after the first k are not part of the instance (the readers do not read
    // them): their problems are warnings.
    for (LintFinding& f : report.findings)
        if (f.severity == Severity::kError && f.file == scen_path && f.agents.size() == 1 &&
            f.agents[0] >= k) {
            f.severity = Severity::kWarning;
            f.message += " (a row after the first " + std::to_string(k) + ")";
        }
    st.agents = std::min(k, st.rows);
    if (rows.empty())
        add(Severity::kError, scen_path, 0, "no-agents", "the scenario has no agent rows");
    if (k > st.rows)
        add(Severity::kError, scen_path, 0, "too-few-rows",
            std::to_string(k) + " agents requested but the file has only " +
                std::to_string(st.rows));
    st.agent_density =
        st.free_cells > 0 ? static_cast<double>(st.agents) / static_cast<double>(st.free_cells) : 0;

    // Among the first k: shared starts or goals.
    std::unordered_map<Cell, int> start_of, goal_of;
    bool agents_ok = st.agents > 0;
    for (int a = 0; a < st.agents; ++a) {
        const Row& r = rows[static_cast<std::size_t>(a)];
        if (!r.usable) {
            agents_ok = false;
            continue;
        }
        for (auto [what, c, owner] :
             {std::tuple{"start", r.start, &start_of}, {"goal", r.goal, &goal_of}}) {
            if (auto [it, fresh] = owner->emplace(c, a); !fresh) {
                add(Severity::kError, scen_path, r.line, std::string("duplicate-") + what,
                    std::string(what) + " " + xy(grid, c) + " is also the " + what + " of agent " +
                        std::to_string(it->second) + " (line " +
                        std::to_string(rows[static_cast<std::size_t>(it->second)].line) + ")",
                    {it->second, a});
                agents_ok = false;
            }
        }
    }
    if (!agents_ok) return report;

    // The whole instance: reachability, distances, feasibility.
    Instance inst;
    inst.grid = grid;
    for (int a = 0; a < st.agents; ++a) {
        inst.starts.push_back(rows[static_cast<std::size_t>(a)].start);
        inst.goals.push_back(rows[static_cast<std::size_t>(a)].goal);
    }
    PointDistances distance(grid);
    long long sum = 0;
    bool reachable = true;
    for (int a = 0; a < st.agents; ++a) {
        const Cell s = inst.starts[a], g = inst.goals[a];
        if (label[s] != label[g]) {
            add(Severity::kError, scen_path, rows[static_cast<std::size_t>(a)].line, "unreachable",
                "the goal " + xy(grid, g) + " of agent " + std::to_string(a) +
                    " is in another connected component than its start " + xy(grid, s),
                {a});
            reachable = false;
            continue;
        }
        sum += distance(s, g);
    }
    if (!reachable) return report;
    st.sum_of_distances = sum;
    if (options.feasibility) {
        const FeasibilityVerdict v = decide_feasibility(inst, options.motion);
        const std::string model =
            options.motion == MotionModel::kRotations ? "" : " without rotations";
        if (!v.feasible)
            add(Severity::kError, scen_path, 0, "infeasible",
                "no plan exists" + model + ": " + v.reason, v.agents);
    }
    return report;
}

}  // namespace hocbs::audit
