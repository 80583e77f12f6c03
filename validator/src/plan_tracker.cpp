// MAPF Tracker action strings: one string of u d l r w (with run-length counts such
// as "5w") per agent, as plain lines, a YAML list, CSV, or a JSON list (plan_json).
#include <stdexcept>

#include "mapfv/input_error.hpp"
#include "plan_formats.hpp"
#include "text.hpp"

namespace mapfv {

namespace {
constexpr std::size_t kMaxActions = 10'000'000;  // per agent, after expansion
// All agents together: a few bytes per line ("9999999w") must not allocate without
// bound (found by fuzzing, fuzz/regressions/plan_tracker).
constexpr std::size_t kMaxTotalActions = 100'000'000;
}  // namespace

std::string expand_tracker_actions(std::string_view actions, const std::string& file,
                                   std::size_t line) {
    std::string out;
    std::size_t count = 0;
    bool have_count = false;
    std::size_t count_pos = 0;
    for (std::size_t i = 0; i < actions.size(); ++i) {
        char c = actions[i];
        if (c >= '0' && c <= '9') {
            if (!have_count) count_pos = i;
            have_count = true;
            count = count * 10 + static_cast<std::size_t>(c - '0');
            if (count > kMaxActions)
                throw InputError(file, line,
                                 "action count at position " + std::to_string(count_pos + 1) +
                                     " is too large (more than " + std::to_string(kMaxActions) +
                                     " steps)");
            continue;
        }
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c != 'u' && c != 'd' && c != 'l' && c != 'r' && c != 'w')
            throw InputError(file, line,
                             "unexpected character " + detail::quote_char(actions[i]) +
                                 " at position " + std::to_string(i + 1) +
                                 " of an action string (expected u, d, l, r, w or a count)");
        if (have_count && count == 0)
            throw InputError(file, line,
                             "action count 0 at position " + std::to_string(count_pos + 1));
        const std::size_t n = have_count ? count : 1;
        if (out.size() + n > kMaxActions)
            throw InputError(file, line,
                             "the action string is too long (more than " +
                                 std::to_string(kMaxActions) + " steps)");
        out.append(n, c);
        count = 0;
        have_count = false;
    }
    if (have_count)
        throw InputError(file, line,
                         "the count at position " + std::to_string(count_pos + 1) +
                             " has no action letter after it");
    return out;
}

std::vector<Path> decode_tracker_actions(const std::vector<std::string>& expanded,
                                         const std::vector<Cell>& starts, bool flip_up_down) {
    std::vector<Path> paths(expanded.size());
    const int down = flip_up_down ? -1 : 1;
    for (std::size_t i = 0; i < expanded.size() && i < starts.size(); ++i) {
        Path& p = paths[i];
        p.reserve(expanded[i].size() + 1);
        Cell c = starts[i];
        p.push_back(c);
        for (char a : expanded[i]) {
            switch (a) {
                case 'u':
                    c.y -= down;
                    break;
                case 'd':
                    c.y += down;
                    break;
                case 'l':
                    c.x -= 1;
                    break;
                case 'r':
                    c.x += 1;
                    break;
                default:
                    break;  // 'w'
            }
            p.push_back(c);
        }
    }
    return paths;
}

std::string encode_tracker_actions(const Path& path, bool flip_up_down) {
    const Path p = trim_trailing_waits(path);
    std::string out;
    char run = 0;
    std::size_t n = 0;
    auto flush = [&] {
        if (n > 1) out += std::to_string(n);
        if (n > 0) out += run;
    };
    for (std::size_t t = 1; t < p.size(); ++t) {
        const long dx = static_cast<long>(p[t].x) - p[t - 1].x;
        const long dy = static_cast<long>(p[t].y) - p[t - 1].y;
        char a;
        if (dx == 0 && dy == 0)
            a = 'w';
        else if (dx == 1 && dy == 0)
            a = 'r';
        else if (dx == -1 && dy == 0)
            a = 'l';
        else if (dx == 0 && dy == 1)
            a = flip_up_down ? 'u' : 'd';
        else if (dx == 0 && dy == -1)
            a = flip_up_down ? 'd' : 'u';
        else
            throw std::invalid_argument("cannot write " + to_string(p[t - 1]) + " -> " +
                                        to_string(p[t]) + " as a MAPF Tracker action");
        if (a != run) {
            flush();
            run = a;
            n = 0;
        }
        ++n;
    }
    flush();
    return out;
}

namespace detail {

namespace {

std::string_view unquote(std::string_view s) {
    s = trim(s);
    if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
        return s.substr(1, s.size() - 2);
    return s;
}

// Records of RFC 4180 CSV (quoted fields may hold commas, quotes as "" and newlines).
struct CsvRecord {
    std::vector<std::string> fields;
    std::size_t line;
};

std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& file) {
    std::vector<CsvRecord> records;
    CsvRecord rec{{}, 1};
    std::string field;
    bool quoted = false, any = false;
    std::size_t line = 1, quote_line = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < text.size() && text[i + 1] == '"') {
                    field += '"';
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                if (c == '\n') ++line;
                if (c != '\r') field += c;
            }
            continue;
        }
        if (c == '"') {
            quoted = true;
            quote_line = line;
            any = true;
        } else if (c == ',') {
            rec.fields.push_back(std::move(field));
            field.clear();
            any = true;
        } else if (c == '\n') {
            if (any || !field.empty()) {
                rec.fields.push_back(std::move(field));
                records.push_back(std::move(rec));
            }
            field.clear();
            rec = CsvRecord{{}, ++line};
            any = false;
        } else if (c != '\r') {
            field += c;
        }
    }
    if (quoted) throw InputError(file, quote_line, "a quoted CSV field is not closed");
    if (any || !trim(field).empty()) {
        rec.fields.push_back(std::move(field));
        records.push_back(std::move(rec));
    }
    return records;
}

std::string lower(std::string_view s) {
    std::string r(trim(s));
    for (char& c : r)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return r;
}

// The Tracker's CSV: a header with "solution_plan" (and usually "agents"), one row
// per instance; the plan field holds the agents' strings separated by newlines.
std::vector<TrackerString> tracker_csv_with_header(std::string_view text, const std::string& file,
                                                   std::size_t k) {
    const auto records = parse_csv(text, file);
    const auto& header = records.front().fields;
    std::size_t plan_col = header.size(), agents_col = header.size();
    for (std::size_t c = 0; c < header.size(); ++c) {
        if (lower(header[c]) == "solution_plan") plan_col = c;
        if (lower(header[c]) == "agents") agents_col = c;
    }
    std::vector<const CsvRecord*> rows;
    for (std::size_t r = 1; r < records.size(); ++r) rows.push_back(&records[r]);
    if (rows.empty()) throw InputError(file, 0, "the CSV has a header but no plan row");
    if (rows.size() > 1 && agents_col < header.size()) {
        std::vector<const CsvRecord*> match;
        for (const CsvRecord* r : rows)
            if (agents_col < r->fields.size() &&
                parse_int64(trim(r->fields[agents_col])) == static_cast<std::int64_t>(k))
                match.push_back(r);
        rows = match;
    }
    if (rows.size() != 1)
        throw InputError(file, 0,
                         "the CSV holds " + std::to_string(records.size() - 1) + " plans and " +
                             std::to_string(rows.size()) +
                             " of them have agents=" + std::to_string(k) + "; keep one row");
    const CsvRecord& row = *rows.front();
    if (plan_col >= row.fields.size())
        throw InputError(file, row.line, "the row has no solution_plan field");
    // Agents are separated by real newlines or by a literal "\n".
    std::string plan;
    const std::string& field = row.fields[plan_col];
    for (std::size_t i = 0; i < field.size(); ++i) {
        if (field[i] == '\\' && i + 1 < field.size() && field[i + 1] == 'n') {
            plan += '\n';
            ++i;
        } else {
            plan += field[i];
        }
    }
    std::vector<TrackerString> out;
    const std::size_t base = row.line;
    std::size_t offset = 0;
    for (const Line& l : split_lines(plan))
        out.push_back({std::string(trim(l.text)), base + offset++});
    return out;
}

}  // namespace

Plan parse_tracker_plan(std::string_view text, const std::string& file,
                        const ReadOptions& options) {
    if (trim(text).empty())  // nobody moves: k empty strings
        return tracker_plan_from_strings(
            std::vector<TrackerString>(options.starts.size(), TrackerString{"", 1}), file, options);
    if (trim(text).front() == '[') {
        Plan p = parse_json_plan(text, file, options);
        if (p.format != PlanFormat::tracker)
            throw InputError(file, 1, "expected a MAPF Tracker list of action strings");
        return p;
    }
    const auto lines = split_lines(text);
    std::size_t first = 0;
    while (is_blank(lines[first].text)) ++first;
    const std::string_view head = trim(lines[first].text);
    std::vector<TrackerString> strings;
    if (lower(head).find("solution_plan") != std::string::npos) {
        strings = tracker_csv_with_header(text, file, options.starts.size());
    } else if (head.front() == '-') {  // YAML list
        for (std::size_t i = first; i < lines.size(); ++i) {
            std::string_view t = trim(lines[i].text);
            if (t.empty() || t == "---" || t.front() == '#') continue;
            if (t.front() != '-')
                throw InputError(
                    file, lines[i].number,
                    "expected a YAML list item '- <actions>', found '" + excerpt(t) + "'");
            strings.push_back({std::string(unquote(t.substr(1))), lines[i].number});
        }
    } else {  // one string per line, or comma-separated strings
        std::size_t content = lines.size();
        while (content > 0 && is_blank(lines[content - 1].text)) --content;
        // Blank lines at the end still count as agents that never move, up to k.
        const std::size_t n = std::min(lines.size(), std::max(content, options.starts.size()));
        for (std::size_t i = 0; i < n; ++i) {
            std::string_view t = trim(lines[i].text);
            if (t.find(',') == std::string_view::npos) {
                strings.push_back({std::string(unquote(t)), lines[i].number});
                continue;
            }
            if (t.back() == ',') t.remove_suffix(1);
            std::size_t b = 0;
            while (true) {
                const std::size_t e = t.find(',', b);
                strings.push_back(
                    {std::string(unquote(t.substr(b, e == std::string_view::npos ? e : e - b))),
                     lines[i].number});
                if (e == std::string_view::npos) break;
                b = e + 1;
            }
        }
    }
    return tracker_plan_from_strings(strings, file, options);
}

Plan tracker_plan_from_strings(const std::vector<TrackerString>& strings, const std::string& file,
                               const ReadOptions& options) {
    if (options.starts.empty())
        throw InputError(file, 0,
                         "MAPF Tracker action strings are relative to the agents' starts: give "
                         "the scenario to read them");
    Plan plan;
    plan.format = PlanFormat::tracker;
    plan.flip_up_down = options.flip_up_down;
    plan.tracker_actions.reserve(strings.size());
    std::size_t total = 0;
    for (const TrackerString& s : strings) {
        plan.tracker_actions.push_back(expand_tracker_actions(s.text, file, s.line));
        total += plan.tracker_actions.back().size();
        if (total > kMaxTotalActions)
            throw InputError(file, s.line,
                             "the action strings are too long together (more than " +
                                 std::to_string(kMaxTotalActions) + " steps in all)");
    }
    plan.paths = decode_tracker_actions(plan.tracker_actions, options.starts, options.flip_up_down);
    return plan;
}

std::string write_tracker_plan(const Plan& plan, const WriteOptions& options) {
    std::string out;
    for (std::size_t i = 0; i < plan.paths.size(); ++i) {
        if (plan.paths[i].empty())
            throw std::invalid_argument("write_plan(tracker): agent " + std::to_string(i) +
                                        " has an empty path");
        try {
            out += encode_tracker_actions(plan.paths[i], options.flip_up_down);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("write_plan(tracker): agent " + std::to_string(i) + ": " +
                                        e.what());
        }
        out += '\n';
    }
    return out;
}

}  // namespace detail
}  // namespace mapfv
