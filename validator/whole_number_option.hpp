// The whole-number options of mapf-validate and mapf-certify: checked on the text,
// before CLI11 converts it, so "-1" never wraps around and 10^23 never clamps. (hocbs has
// its own copy of this rule in src/cli/numbers.cpp; the validator shares no code with the
// solver.)
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace mapfv::cli {

// An option in [min, max] ("a whole number of UNIT from MIN to MAX" in the message).
inline CLI::Validator whole_in(std::uint64_t min, std::uint64_t max, const std::string& unit) {
    const std::string words = "a whole number" + (unit.empty() ? "" : " of " + unit) + " from " +
                              std::to_string(min) + " to " + std::to_string(max);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            std::string_view s = text;
            while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
            while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
            if (!s.empty() && s.front() == '+') s.remove_prefix(1);
            std::uint64_t v = 0;
            const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            const bool ok = !s.empty() && ec == std::errc() && ptr == s.data() + s.size() &&
                            v >= min && v <= max;
            return ok ? "" : "expected " + words + ", got '" + text.substr(0, 40) + "'";
        },
        "INT in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

}  // namespace mapfv::cli
