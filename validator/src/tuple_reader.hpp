// Internal: a cursor over one line of "(a,b)" tuples, for the lacam and CBSH readers.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <utility>

#include "mapfv/input_error.hpp"
#include "text.hpp"

namespace mapfv::detail {

// A cursor over one line for "(a,b)" tuples; errors name the 1-based column.
class TupleReader {
  public:
    TupleReader(std::string_view s, const std::string& file, std::size_t line)
        : s_(s), file_(file), line_(line) {}
    void skip_spaces() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
    }
    bool at_end() {
        skip_spaces();
        return i_ >= s_.size();
    }
    bool consume(std::string_view token) {
        skip_spaces();
        if (s_.substr(i_, token.size()) == token) {
            i_ += token.size();
            return true;
        }
        return false;
    }
    void expect(std::string_view token, std::string_view what) {
        if (!consume(token)) fail("expected " + std::string(what));
    }
    int integer() {
        skip_spaces();
        std::size_t b = i_;
        if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) ++i_;
        while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
        auto v = parse_int64(s_.substr(b, i_ - b));
        if (!v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max()) {
            i_ = b;
            fail("expected an integer");
        }
        return static_cast<int>(*v);
    }
    // "(a,b)" -> {a, b}
    std::pair<int, int> tuple() {
        expect("(", "'('");
        int a = integer();
        expect(",", "','");
        int b = integer();
        expect(")", "')'");
        return {a, b};
    }
    [[noreturn]] void fail(const std::string& what) const {
        std::string found = i_ < s_.size() ? "'" + excerpt(s_.substr(i_), 12) + "'" : "the end";
        throw InputError(file_, line_,
                         what + " at column " + std::to_string(i_ + 1) + ", found " + found);
    }
    std::size_t pos() const { return i_; }

  private:
    std::string_view s_;
    const std::string& file_;
    std::size_t line_;
    std::size_t i_ = 0;
};

}  // namespace mapfv::detail
