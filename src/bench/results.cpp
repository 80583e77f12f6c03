// The results CSV: writing, strict reading by column name, merging.
#include "bench/results.hpp"

#include <algorithm>
#include <charconv>
#include <ostream>
#include <tuple>

#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace hocbs::bench {

namespace {

std::string class_column(const char* prefix, int c) {
    std::string name = to_string(static_cast<ConflictClass>(c));
    std::replace(name.begin(), name.end(), '-', '_');
    return std::string(prefix) + name;
}

std::string format_double(double v) {
    char buf[64];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
    return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

// Splits CSV text into records of fields (RFC 4180; CRLF or LF; quoted fields may hold
// line breaks). Each record carries the line it starts on.
std::vector<std::pair<int, std::vector<std::string>>> split_csv(const std::string& text,
                                                                const std::string& file) {
    std::vector<std::pair<int, std::vector<std::string>>> records;
    std::vector<std::string> fields;
    std::string field;
    int line = 1;
    int record_line = 1;
    bool in_quotes = false;
    bool field_started = false;
    auto end_field = [&] {
        fields.push_back(std::move(field));
        field.clear();
        field_started = false;
    };
    auto end_record = [&] {
        end_field();
        if (!(fields.size() == 1 && fields[0].empty()))
            records.emplace_back(record_line, std::move(fields));
        fields.clear();
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_quotes) {
            if (c == '"') {
                if (i + 1 < text.size() && text[i + 1] == '"') {
                    field += '"';
                    ++i;
                } else {
                    in_quotes = false;
                    if (i + 1 < text.size() && text[i + 1] != ',' && text[i + 1] != '\n' &&
                        text[i + 1] != '\r')
                        throw InputError(file, line, "unexpected character after a closing quote");
                }
            } else {
                if (c == '\n') ++line;
                field += c;
            }
            continue;
        }
        if (c == '"') {
            if (field_started || !field.empty())
                throw InputError(file, line, "a quote inside an unquoted field");
            in_quotes = true;
            field_started = true;
        } else if (c == ',') {
            end_field();
        } else if (c == '\r') {
            if (i + 1 < text.size() && text[i + 1] == '\n') continue;
            field += c;
        } else if (c == '\n') {
            end_record();
            ++line;
            record_line = line;
        } else {
            field += c;
        }
    }
    if (in_quotes) throw InputError(file, record_line, "unterminated quoted field");
    if (!field.empty() || !fields.empty() || field_started) end_record();
    return records;
}

template <class T>
T parse_number(const std::string& s, const std::string& file, int line, const std::string& column) {
    T value{};
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || ptr != s.data() + s.size())
        throw InputError(file, line, "column " + column + ": not a number: '" + s + "'");
    return value;
}

}  // namespace

std::string RunRecord::key() const {
    return map + "|" + scen + "|" + std::to_string(k) + "|" + solver;
}

const std::vector<std::string>& results_columns() {
    static const std::vector<std::string> columns = [] {
        std::vector<std::string> c = {
            "suite",     "map",         "scen",         "instance",    "k",        "solver",
            "status",    "valid",       "violation",    "soc",         "makespan", "lower_bound",
            "runtime_s", "ct_expanded", "ct_generated", "ll_expanded", "ll_calls"};
        for (int i = 0; i < kNumConflictClasses; ++i) c.push_back(class_column("classified_", i));
        for (int i = 0; i < kNumConflictClasses; ++i) c.push_back(class_column("split_on_", i));
        for (const char* s : {"peak_memory_bytes", "time_limit_s", "reason", "host"})
            c.push_back(s);
        return c;
    }();
    return columns;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csv_header() {
    std::string out;
    for (const std::string& c : results_columns()) out += (out.empty() ? "" : ",") + csv_field(c);
    return out;
}

std::string csv_row(const RunRecord& r) {
    std::vector<std::string> f = {r.suite,
                                  r.map,
                                  r.scen,
                                  r.instance,
                                  std::to_string(r.k),
                                  r.solver,
                                  r.status,
                                  r.valid,
                                  r.violation,
                                  std::to_string(r.soc),
                                  std::to_string(r.makespan),
                                  std::to_string(r.lower_bound),
                                  format_double(r.runtime_s),
                                  std::to_string(r.ct_expanded),
                                  std::to_string(r.ct_generated),
                                  std::to_string(r.ll_expanded),
                                  std::to_string(r.ll_calls)};
    for (long long v : r.classified) f.push_back(std::to_string(v));
    for (long long v : r.split_on) f.push_back(std::to_string(v));
    f.push_back(std::to_string(r.peak_memory_bytes));
    f.push_back(format_double(r.time_limit_s));
    f.push_back(r.reason);
    f.push_back(r.host);
    std::string out;
    for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + csv_field(f[i]);
    return out;
}

std::vector<RunRecord> parse_results(const std::string& text, const std::string& file) {
    const auto records = split_csv(text, file);
    if (records.empty()) throw InputError(file, 1, "empty results file: expected a CSV header");
    const std::vector<std::string>& header = records[0].second;
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (!index.emplace(header[i], i).second)
            throw InputError(file, records[0].first, "duplicate column '" + header[i] + "'");
    }
    for (const char* required : {"suite", "map", "scen", "k", "solver", "status"}) {
        if (!index.count(required))
            throw InputError(
                file, records[0].first,
                std::string("missing column '") + required + "' (not a hocbs bench results file?)");
    }
    std::vector<RunRecord> out;
    for (std::size_t n = 1; n < records.size(); ++n) {
        const int line = records[n].first;  // (no structured binding: clang 14 cannot
        const auto& f = records[n].second;  // capture one in the lambdas below)
        if (f.size() != header.size())
            throw InputError(file, line,
                             "expected " + std::to_string(header.size()) + " fields, got " +
                                 std::to_string(f.size()));
        auto get = [&](const std::string& col) -> const std::string* {
            const auto it = index.find(col);
            return it == index.end() ? nullptr : &f[it->second];
        };
        auto str = [&](const std::string& col, std::string& field) {
            if (const std::string* v = get(col)) field = *v;
        };
        auto num = [&](const std::string& col, auto& field) {
            const std::string* v = get(col);
            if (v && !v->empty())
                field = parse_number<std::decay_t<decltype(field)>>(*v, file, line, col);
        };
        RunRecord r;
        str("suite", r.suite);
        str("map", r.map);
        str("scen", r.scen);
        str("instance", r.instance);
        num("k", r.k);
        str("solver", r.solver);
        str("status", r.status);
        str("valid", r.valid);
        str("violation", r.violation);
        num("soc", r.soc);
        num("makespan", r.makespan);
        num("lower_bound", r.lower_bound);
        num("runtime_s", r.runtime_s);
        num("ct_expanded", r.ct_expanded);
        num("ct_generated", r.ct_generated);
        num("ll_expanded", r.ll_expanded);
        num("ll_calls", r.ll_calls);
        for (int i = 0; i < kNumConflictClasses; ++i) {
            num(class_column("classified_", i), r.classified[static_cast<std::size_t>(i)]);
            num(class_column("split_on_", i), r.split_on[static_cast<std::size_t>(i)]);
        }
        num("peak_memory_bytes", r.peak_memory_bytes);
        num("time_limit_s", r.time_limit_s);
        str("reason", r.reason);
        str("host", r.host);
        if (r.k <= 0) throw InputError(file, line, "column k: expected a positive agent count");
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<RunRecord> read_results(const std::string& path) {
    return parse_results(read_file(path), path);
}

void write_results(std::ostream& out, const std::vector<RunRecord>& records) {
    out << csv_header() << '\n';
    for (const RunRecord& r : records) out << csv_row(r) << '\n';
}

std::vector<RunRecord> merge_results(const std::vector<std::vector<RunRecord>>& lists) {
    std::map<std::string, RunRecord> by_key;
    for (const auto& list : lists)
        for (const RunRecord& r : list) by_key.insert_or_assign(r.key(), r);
    std::vector<RunRecord> out;
    out.reserve(by_key.size());
    for (auto& [key, r] : by_key) out.push_back(std::move(r));
    std::sort(out.begin(), out.end(), [](const RunRecord& a, const RunRecord& b) {
        if (a.suite != b.suite) return a.suite < b.suite;
        if (a.map != b.map) return a.map < b.map;
        if (a.k != b.k) return a.k < b.k;
        if (a.scen != b.scen) return natural_less(a.scen, b.scen);
        return a.solver < b.solver;
    });
    return out;
}

}  // namespace hocbs::bench
