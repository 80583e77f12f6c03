// Internal text helpers shared by the readers: lines with numbers, trimming, numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mapfv::detail {

struct Line {
    std::string_view text;  ///< without the line break (and without a trailing '\r')
    std::size_t number;     ///< 1-based
};

/// Splits at '\n'; strips one trailing '\r' per line; a final line break does not
/// start an extra empty line.
std::vector<Line> split_lines(std::string_view text);

std::string_view trim(std::string_view s);
bool is_blank(std::string_view s);

/// A whole-string decimal integer with optional sign; std::nullopt if it is not one
/// or does not fit in int64.
std::optional<std::int64_t> parse_int64(std::string_view s);
/// A whole-string decimal number (integer or with fraction/exponent).
std::optional<double> parse_double(std::string_view s);

/// Fields separated by runs of spaces and tabs.
std::vector<std::string_view> split_whitespace(std::string_view s);

/// The 1-based line of byte `offset` in text.
std::size_t line_of_offset(std::string_view text, std::size_t offset);

/// `s` quoted for a message: 'x', or a code like '\x01' for control characters.
std::string quote_char(char c);
/// A prefix of s for messages: at most n characters, "..." appended when cut, and
/// control bytes other than tab written as \xNN.
std::string excerpt(std::string_view s, std::size_t n = 40);

}  // namespace mapfv::detail
