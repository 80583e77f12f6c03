// This project's JSON plan ({"status","soc","makespan","paths"}), read with a SAX
// parser that knows the line of every value, and written by hand (big plans).
#include <algorithm>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "mapfv/input_error.hpp"
#include "plan_formats.hpp"
#include "text.hpp"

namespace mapfv::detail {

namespace {

// A char iterator that records how far the parser has read, so that the SAX
// handler knows the position (and so the line) of each value.
class TrackingIterator {
  public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    TrackingIterator() = default;
    TrackingIterator(const char* p, const char** furthest) : p_(p), furthest_(furthest) {}
    reference operator*() const { return *p_; }
    TrackingIterator& operator++() {
        ++p_;
        if (furthest_ != nullptr && p_ > *furthest_) *furthest_ = p_;
        return *this;
    }
    TrackingIterator operator++(int) {
        TrackingIterator old = *this;
        ++*this;
        return old;
    }
    friend bool operator==(const TrackingIterator& a, const TrackingIterator& b) {
        return a.p_ == b.p_;
    }

  private:
    const char* p_ = nullptr;
    const char** furthest_ = nullptr;
};

using json = nlohmann::json;

class PlanSax {
  public:
    PlanSax(std::string_view text, const std::string& file, const char* const* furthest)
        : text_(text), file_(file), furthest_(furthest) {}

    Plan plan;
    bool is_list = false;  // a top-level list: MAPF Tracker strings
    std::vector<TrackerString> strings;
    bool saw_paths = false;

    bool null() { return scalar(Scalar::null, 0, nullptr); }
    bool boolean(bool) { return scalar(Scalar::other, 0, nullptr); }
    bool number_integer(json::number_integer_t v) { return scalar(Scalar::integer, v, nullptr); }
    bool number_unsigned(json::number_unsigned_t v) {
        if (v > static_cast<json::number_unsigned_t>(std::numeric_limits<std::int64_t>::max()))
            return scalar(Scalar::huge, 0, nullptr);
        return scalar(Scalar::integer, static_cast<std::int64_t>(v), nullptr);
    }
    bool number_float(json::number_float_t, const std::string&) {
        return scalar(Scalar::other, 0, nullptr);
    }
    bool string(std::string& s) { return scalar(Scalar::string, 0, &s); }
    bool binary(json::binary_t&) { return scalar(Scalar::other, 0, nullptr); }

    bool start_object(std::size_t) {
        if (stack_.empty()) {
            stack_.push_back(Ctx::object);
            return true;
        }
        switch (stack_.back()) {
            case Ctx::skip:
                ++skip_depth_;
                return true;
            case Ctx::object:
                value_for_key(Scalar::other);
                begin_skip();
                return true;
            default:
                wrong_value();
                return false;
        }
    }
    bool start_array(std::size_t) {
        if (stack_.empty()) {
            stack_.push_back(Ctx::list);
            is_list = true;
            return true;
        }
        switch (stack_.back()) {
            case Ctx::skip:
                ++skip_depth_;
                return true;
            case Ctx::object:
                if (key_ == "paths") {
                    saw_paths = true;
                    stack_.push_back(Ctx::paths);
                } else {
                    value_for_key(Scalar::other);
                    begin_skip();
                }
                return true;
            case Ctx::paths:
                plan.paths.emplace_back();
                stack_.push_back(Ctx::path);
                return true;
            case Ctx::path:
                cell_n_ = 0;
                stack_.push_back(Ctx::cell);
                return true;
            default:
                wrong_value();
                return false;
        }
    }
    bool end_object() { return end(); }
    bool end_array() {
        if (!stack_.empty() && stack_.back() == Ctx::cell) {
            if (cell_n_ != 2) wrong_value();
            plan.paths.back().push_back({static_cast<int>(cell_[0]), static_cast<int>(cell_[1])});
        }
        return end();
    }
    bool key(std::string& k) {
        if (!stack_.empty() && stack_.back() == Ctx::object) {
            if (k == "paths" || k == "status" || k == "soc" || k == "makespan") {
                if (!seen_keys_.insert(k).second)
                    throw InputError(file_, line(), "a second \"" + k + "\" key");
            }
            key_ = k;
        }
        return true;
    }
    bool parse_error(std::size_t position, const std::string&,
                     const nlohmann::detail::exception& ex) {
        std::string what = ex.what();
        // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
        const std::size_t column = what.find("column ");
        const std::size_t colon =
            column == std::string::npos ? what.find("] ") : what.find(": ", column);
        if (colon != std::string::npos) what = what.substr(colon + 2);
        // At the end of the input, point at the last line with content.
        std::size_t offset = std::min(position == 0 ? 0 : position - 1, text_.size());
        if (offset == text_.size())
            while (offset > 0 &&
                   std::string_view(" \t\r\n").find(text_[offset - 1]) != std::string_view::npos)
                --offset;
        throw InputError(file_, line_of_offset(text_, offset), "JSON " + what);
    }

  private:
    enum class Ctx { object, paths, path, cell, list, skip };
    enum class Scalar { null, integer, huge, string, other };

    std::string_view text_;
    const std::string& file_;
    const char* const* furthest_;
    std::vector<Ctx> stack_;
    std::size_t skip_depth_ = 0;
    std::string key_;
    std::set<std::string> seen_keys_;
    int cell_n_ = 0;
    std::int64_t cell_[2] = {0, 0};

    std::size_t line() const {
        const std::size_t read = static_cast<std::size_t>(*furthest_ - text_.data());
        return line_of_offset(text_, read == 0 ? 0 : read - 1);
    }
    void begin_skip() {
        stack_.push_back(Ctx::skip);
        skip_depth_ = 1;
    }
    bool end() {
        if (stack_.empty()) return true;
        if (stack_.back() == Ctx::skip) {
            if (--skip_depth_ == 0) stack_.pop_back();
            return true;
        }
        stack_.pop_back();
        return true;
    }
    std::string where() const {
        if (stack_.empty()) return "the top level";
        std::string w = "paths";
        if (stack_.back() == Ctx::paths) return "paths[" + std::to_string(plan.paths.size()) + "]";
        if (stack_.back() == Ctx::path || stack_.back() == Ctx::cell)
            return w + "[" + std::to_string(plan.paths.size() - 1) + "][" +
                   std::to_string(plan.paths.back().size()) + "]";
        if (stack_.back() == Ctx::list) return "item " + std::to_string(strings.size());
        return "\"" + key_ + "\"";
    }
    [[noreturn]] void wrong_value() const {
        const Ctx c = stack_.back();
        if (c == Ctx::paths)
            throw InputError(file_, line(), where() + " must be a list of cells [[x, y], ...]");
        if (c == Ctx::path || c == Ctx::cell)
            throw InputError(file_, line(), where() + " must be a cell [x, y] of two integers");
        if (c == Ctx::list)
            throw InputError(file_, line(),
                             where() + " of the MAPF Tracker list must be an action string");
        throw InputError(file_, line(), "unexpected value");
    }
    void value_for_key(Scalar kind) {
        if (key_ == "paths" && kind != Scalar::null)
            throw InputError(file_, line(), "\"paths\" must be a list of paths");
        if (key_ == "status" && kind != Scalar::string)
            throw InputError(file_, line(), "\"status\" must be a string");
        if ((key_ == "soc" || key_ == "makespan") && kind != Scalar::integer &&
            kind != Scalar::null)
            throw InputError(file_, line(), "\"" + key_ + "\" must be an integer or null");
    }
    bool scalar(Scalar kind, std::int64_t value, std::string* s) {
        if (stack_.empty())
            throw InputError(file_, line(),
                             "expected a JSON object (a hocbs plan) or a list of strings (MAPF "
                             "Tracker)");
        switch (stack_.back()) {
            case Ctx::skip:
                return true;
            case Ctx::object:
                value_for_key(kind);
                if (key_ == "status") plan.status = *s;
                if (key_ == "soc" && kind == Scalar::integer) plan.soc = value;
                if (key_ == "makespan" && kind == Scalar::integer) plan.makespan = value;
                if (key_ == "paths") saw_paths = true;  // "paths": null
                return true;
            case Ctx::cell:
                if (kind != Scalar::integer || cell_n_ >= 2 ||
                    value < std::numeric_limits<int>::min() ||
                    value > std::numeric_limits<int>::max())
                    wrong_value();
                cell_[cell_n_++] = value;
                return true;
            case Ctx::list:
                if (kind != Scalar::string) wrong_value();
                strings.push_back({std::move(*s), line()});
                return true;
            default:
                wrong_value();
        }
    }
};

}  // namespace

Plan parse_json_plan(std::string_view text, const std::string& file, const ReadOptions& options) {
    const char* furthest = text.data();
    PlanSax sax(text, file, &furthest);
    TrackingIterator first(text.data(), &furthest), last(text.data() + text.size(), nullptr);
    json::sax_parse(first, last, &sax);
    if (sax.is_list) return tracker_plan_from_strings(sax.strings, file, options);
    Plan plan = std::move(sax.plan);
    plan.format = PlanFormat::json;
    if (!sax.saw_paths && !plan.status)
        throw InputError(file, 0, "the JSON plan has no \"paths\" (and no \"status\")");
    return plan;
}

std::string write_json_plan(const Plan& plan) {
    auto [soc, makespan] = soc_and_makespan_to_last_cells(plan);
    std::string out = "{\n  \"status\": " + json(plan.status.value_or("unknown")).dump() +
                      ",\n  \"soc\": " + std::to_string(plan.soc.value_or(soc)) +
                      ",\n  \"makespan\": " + std::to_string(plan.makespan.value_or(makespan)) +
                      ",\n  \"paths\": [";
    for (std::size_t i = 0; i < plan.paths.size(); ++i) {
        out += i == 0 ? "\n    [" : ",\n    [";
        const Path& p = plan.paths[i];
        for (std::size_t t = 0; t < p.size(); ++t) {
            if (t > 0) out += ',';
            out += '[';
            out += std::to_string(p[t].x);
            out += ',';
            out += std::to_string(p[t].y);
            out += ']';
        }
        out += ']';
    }
    out += plan.paths.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

}  // namespace mapfv::detail
