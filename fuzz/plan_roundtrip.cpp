// Fuzz harness for one plan-format reader of the validator (compiled once per format
// with HOCBS_FUZZ_PLAN_FORMAT = json, lacam, cbsh or tracker). Input: the plan text;
// for tracker a prefix byte (bits 0-2: k - 1 starts, bit 7: flip up/down) and 2k
// bytes of start cells come first. Properties:
//  * the reader throws its typed InputError (FILE:LINE: message) or returns a plan;
//  * the plan written in *every* format either fails exactly when the format cannot
//    hold it (std::invalid_argument: an empty path for lacam/cbsh/tracker, a step that
//    is not a unit move for tracker) or is read back by that format's reader (and
//    recognised by format detection) as the same motion;
//  * in its own format the round trip also keeps the exact paths (json, lacam) and
//    the claimed status/SOC/makespan, and writing again gives the same text.
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include <mapfv/input_error.hpp>
#include <mapfv/plan.hpp>

#include "fuzz_support.hpp"

#ifndef HOCBS_FUZZ_PLAN_FORMAT
#error "define HOCBS_FUZZ_PLAN_FORMAT (json, lacam, cbsh or tracker)"
#endif
#define HOCBS_FUZZ_STR2(x) #x
#define HOCBS_FUZZ_STR(x) HOCBS_FUZZ_STR2(x)

namespace {

using hocbs::fuzz::check_input_error;
using mapfv::Cell;
using mapfv::Path;
using mapfv::Plan;
using mapfv::PlanFormat;

const PlanFormat kFormat = *mapfv::plan_format_from_string(HOCBS_FUZZ_STR(HOCBS_FUZZ_PLAN_FORMAT));

std::string show(const std::vector<Path>& paths) {
    std::string s;
    for (const Path& p : paths) {
        s += "[";
        for (Cell c : p) s += mapfv::to_string(c);
        s += "]\n";
    }
    return s;
}

// Why `format` cannot hold the plan, or "" when it can.
std::string unwritable(const Plan& plan, PlanFormat format) {
    if (format == PlanFormat::json) return "";
    for (const Path& p : plan.paths) {
        if (p.empty()) return "an empty path";
        if (format != PlanFormat::tracker) continue;
        for (std::size_t t = 1; t < p.size(); ++t)
            if (std::llabs(static_cast<long long>(p[t].x) - p[t - 1].x) +
                    std::llabs(static_cast<long long>(p[t].y) - p[t - 1].y) >
                1)
                return "a jump";
    }
    // An empty plan is written as an empty file (cbsh) or as "no strings" (tracker),
    // which those formats read as an error / as one unmoving agent per start: they
    // cannot say "zero agents". Not a writer error, but no round trip either.
    return "";
}

bool cannot_say_zero_agents(const Plan& plan, PlanFormat format) {
    return plan.paths.empty() && (format == PlanFormat::cbsh || format == PlanFormat::tracker);
}

// The first cells of the paths: the starts a Tracker reader needs.
std::vector<Cell> first_cells(const Plan& plan) {
    std::vector<Cell> starts;
    for (const Path& p : plan.paths) starts.push_back(p.front());
    return starts;
}

std::pair<std::int64_t, std::int64_t> soc_makespan(const Plan& plan) {
    std::int64_t soc = 0, makespan = 0;
    for (const Path& p : plan.paths) {
        if (p.empty()) continue;
        const std::int64_t c = mapfv::path_cost(p, p.back());
        soc += c;
        makespan = std::max(makespan, c);
    }
    return {soc, makespan};
}

void check_round_trip(const Plan& plan, PlanFormat format, bool flip) {
    const std::string fname(mapfv::to_string(format));
    mapfv::WriteOptions wo;
    wo.flip_up_down = flip;
    const std::string why = unwritable(plan, format);
    std::string text;
    try {
        text = mapfv::write_plan(plan, format, wo);
    } catch (const std::invalid_argument& e) {
        FUZZ_CHECK(!why.empty(), "write_plan(" + fname + ") refused a writable plan: " + e.what() +
                                     "\n" + show(plan.paths));
        return;
    }
    FUZZ_CHECK(why.empty(), "write_plan(" + fname + ") wrote a plan with " + why);
    if (cannot_say_zero_agents(plan, format)) return;

    mapfv::ReadOptions ro;
    ro.format = format;
    ro.flip_up_down = flip;
    if (format == PlanFormat::tracker) ro.starts = first_cells(plan);
    Plan again;
    try {
        again = mapfv::parse_plan(text, "written." + fname, ro);
    } catch (const mapfv::InputError& e) {
        FUZZ_CHECK(false, "the " + fname + " writer's output does not parse: " + e.what() +
                              "\n--- written ---\n" + text);
    }
    FUZZ_CHECK(again.format == format, "read back in another format");
    FUZZ_CHECK(mapfv::same_motion(plan.paths, again.paths),
               "the motion changed through " + fname + ":\n" + show(plan.paths) +
                   "--- became ---\n" + show(again.paths) + "--- written ---\n" + text);
    // Format detection recognises the writer's output (unless it is blank: a Tracker
    // plan where nobody moves).
    if (text.find_first_not_of(" \t\r\n") != std::string::npos) {
        try {
            const PlanFormat detected = mapfv::detect_plan_format(text, "written." + fname);
            FUZZ_CHECK(detected == format, "the " + fname + " writer's output is detected as " +
                                               std::string(mapfv::to_string(detected)) +
                                               "\n--- written ---\n" + text);
        } catch (const mapfv::InputError& e) {
            FUZZ_CHECK(false, "the " + fname + " writer's output is not recognised: " + e.what() +
                                  "\n--- written ---\n" + text);
        }
    }
    // json and lacam carry the claims: what was there, else the computed values.
    const auto [soc, makespan] = soc_makespan(plan);
    if (format == PlanFormat::json) {
        FUZZ_CHECK(again.paths == plan.paths, "json changed the exact paths");
        FUZZ_CHECK(again.status == plan.status.value_or("unknown"), "json changed the status");
        FUZZ_CHECK(again.soc == plan.soc.value_or(soc), "json changed the soc");
        FUZZ_CHECK(again.makespan == plan.makespan.value_or(makespan), "json changed the makespan");
    }
    if (format == PlanFormat::lacam) {
        FUZZ_CHECK(again.soc == plan.soc.value_or(soc), "lacam changed the soc");
        FUZZ_CHECK(again.makespan == plan.makespan.value_or(makespan),
                   "lacam changed the makespan");
        FUZZ_CHECK(again.status == std::string(plan.paths.empty() ? "unsolved" : "solved"),
                   "lacam solved= does not say whether there are paths");
    }
    // Writing what was read gives the same text (json/lacam keep the claims they wrote;
    // cbsh/tracker are canonical after one trim).
    std::string text2;
    try {
        text2 = mapfv::write_plan(again, format, wo);
    } catch (const std::invalid_argument& e) {
        FUZZ_CHECK(false, "cannot write back what the " + fname + " reader returned: " + e.what());
    }
    FUZZ_CHECK(text2 == text, "write(read(write(p))) != write(p) in " + fname + ":\n" + text +
                                  "--- second ---\n" + text2);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    hocbs::fuzz::Bytes bytes(data, size);
    mapfv::ReadOptions options;
    options.format = kFormat;
    if (kFormat == PlanFormat::tracker) {
        const std::uint8_t mode = bytes.byte();
        const int k = 1 + (mode & 7);
        options.flip_up_down = (mode & 0x80) != 0;
        for (int i = 0; i < k; ++i) {
            const int x = bytes.in_range(-2, 13), y = bytes.in_range(-2, 13);
            options.starts.push_back({x, y});
        }
    }
    const std::string_view text = bytes.rest();
    const std::string file = "fuzz.plan";
    Plan plan;
    try {
        plan = mapfv::parse_plan(text, file, options);
    } catch (const mapfv::InputError& e) {
        check_input_error(e, text, file);
        return 0;
    }
    FUZZ_CHECK(plan.format == kFormat, "parse_plan returned another format");
    if (kFormat == PlanFormat::tracker) {
        FUZZ_CHECK(plan.tracker_actions.size() == plan.paths.size(), "one action string per path");
        for (std::size_t i = 0; i < plan.paths.size(); ++i) {
            if (i >= options.starts.size()) {
                FUZZ_CHECK(plan.paths[i].empty(), "an agent without a start has a path");
                continue;
            }
            FUZZ_CHECK(plan.paths[i].size() == plan.tracker_actions[i].size() + 1 &&
                           plan.paths[i].front() == options.starts[i],
                       "a Tracker path does not start at its start with one cell per action");
        }
    }
    // Run-length Tracker strings make huge plans from a few bytes ("9999999w"); writing
    // those four times is slow and tests nothing new.
    std::size_t cells = 0;
    for (const Path& p : plan.paths) cells += p.size();
    if (cells > 100'000) return 0;
    for (PlanFormat f :
         {PlanFormat::json, PlanFormat::lacam, PlanFormat::cbsh, PlanFormat::tracker})
        check_round_trip(plan, f, options.flip_up_down);
    return 0;
}
