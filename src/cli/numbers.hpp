// Numeric command-line options that mean what they say: the text must be a finite
// number (a whole number for integer options) inside the option's documented range,
// else the parse fails with "--name: expected <the range in words>, got '<text>'"
// (exit 2). Used by every numeric option of every subcommand (docs/input.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace hocbs::cli {

// A closed range [min, max] of whole numbers, e.g. {1, 1'000'000, "agents"}.
struct WholeRange {
    std::int64_t min = 0;
    std::uint64_t max = 0;
    std::string unit;  // "agents", "CT nodes", ... ("" for a plain number)
};

// A range of finite reals, each end closed or open ([min, max] by default).
struct RealRange {
    double min = 0;
    double max = 0;
    bool min_open = false;
    std::string unit;  // "seconds", ...
    bool max_open = false;
};

// The range in words, e.g. "a whole number of agents from 1 to 1000000", "a number of
// seconds greater than 0 and at most 1000000", "a number at least 0 and less than 1".
std::string describe(const WholeRange& range);
std::string describe(const RealRange& range);

// "" when `text` is in the range, else "expected <describe(range)>, got '<text>'".
std::string check_whole(const std::string& text, const WholeRange& range);
std::string check_real(const std::string& text, const RealRange& range);

// add_option plus the range check (which runs on the text, before CLI11 converts it,
// so "-1" never wraps around in an unsigned option and "nan" never reaches a double).
template <class T>
CLI::Option* add_whole(CLI::App* app, const std::string& names, T& value, const std::string& help,
                       const WholeRange& range) {
    return app->add_option(names, value, help)
        ->check(CLI::Validator(
            [range](std::string& text) { return check_whole(text, range); },
            "INT in [" + std::to_string(range.min) + ", " + std::to_string(range.max) + "]"));
}

template <class T>
CLI::Option* add_real(CLI::App* app, const std::string& names, T& value, const std::string& help,
                      const RealRange& range) {
    return app->add_option(names, value, help)
        ->check(CLI::Validator([range](std::string& text) { return check_real(text, range); },
                               "NUMBER " + describe(range)));
}

// The ranges shared by several subcommands (so that the same option means the same
// thing everywhere).
inline constexpr double kMaxSeconds = 1e6;  // about 11.6 days
RealRange seconds_range();                  // (0, kMaxSeconds]
WholeRange agents_range();                  // [1, 10^7]
WholeRange node_limit_range();              // [1, 10^18]
WholeRange memory_mb_range();               // [16, 2^24] MB
WholeRange seed_range();                    // [0, 2^64 - 1]

}  // namespace hocbs::cli
