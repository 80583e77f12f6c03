// Plans (one path per agent) and the readers/writers of the four plan formats of
// docs/formats.md: this project's JSON, lacam/pibt2 results, CBSH2-RTC/EECBS paths and
// MAPF Tracker action strings, with detection of the format from the content.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapfv/cell.hpp"

namespace mapfv {

/// path[t] is the agent's cell at time t; after the path ends the agent stays at
/// its last cell (and can still collide).
using Path = std::vector<Cell>;

enum class PlanFormat {
    automatic,  ///< only for reading: detect from the content
    json,       ///< {"status":..,"soc":..,"makespan":..,"paths":[[[x,y],...],...]}
    lacam,      ///< lacam/lacam2/lacam3/pibt2 result file (key=value, t:(x,y),...)
    cbsh,       ///< CBSH2-RTC/EECBS --outputPaths: "Agent i: (row,col)->..."
    tracker,    ///< MAPF Tracker action strings (u d l r w, run-length counts)
};

/// "auto", "json", "lacam", "cbsh", "tracker".
std::string_view to_string(PlanFormat format);
/// The inverse of to_string; std::nullopt for an unknown name.
std::optional<PlanFormat> plan_format_from_string(std::string_view name);

struct Plan {
    std::vector<Path> paths;
    PlanFormat format = PlanFormat::json;  ///< the format it was read from
    /// What the file says about itself, when it does (JSON "status"/"soc"/"makespan";
    /// lacam "solved="/"soc="/"makespan=" with status "solved" or "unsolved").
    std::optional<std::string> status;
    std::optional<std::int64_t> soc;
    std::optional<std::int64_t> makespan;
    /// MAPF Tracker only: the action strings expanded to one letter per step
    /// (u d l r w), and the up/down convention they were decoded with. Kept so that
    /// the checker can tell whether the other convention would reach the goals.
    std::vector<std::string> tracker_actions;
    bool flip_up_down = false;
};

struct ReadOptions {
    PlanFormat format = PlanFormat::automatic;
    /// MAPF Tracker: false = documented convention ('d' is y+1); true swaps u and d.
    bool flip_up_down = false;
    /// The agents' starts: required for the MAPF Tracker format (action strings are
    /// relative to them); its size is also used to pick the row of a multi-row
    /// Tracker CSV (the row whose "agents" column equals it).
    std::vector<Cell> starts;
};

/// The format of plan text, from its content: '{' -> json; '[' -> tracker (JSON
/// list); "Agent <i>:" lines -> cbsh; "key=value" or "<t>:(" lines -> lacam; "- "
/// YAML items, a CSV header with "solution_plan", or lines of u/d/l/r/w and digits
/// -> tracker. Throws InputError if the text is empty or matches none of these.
PlanFormat detect_plan_format(std::string_view text, const std::string& file_name);

/// The largest plan file read_plan takes, in bytes (plans outgrow maps).
inline constexpr std::size_t kMaxPlanFileBytes = std::size_t{1} << 30;

/// Parses plan text. Throws InputError with file:line on malformed content. A plan
/// with the wrong number of paths is not an input error (the checker reports it).
Plan parse_plan(std::string_view text, const std::string& file_name,
                const ReadOptions& options = {});
Plan read_plan(const std::filesystem::path& file, const ReadOptions& options = {});

struct WriteOptions {
    /// lacam: the "starts=" and "goals=" lines (default: first/last cells of paths).
    std::vector<Cell> starts;
    std::vector<Cell> goals;
    std::string map_file;          ///< lacam "map_file="
    std::string solver = "mapfv";  ///< lacam "solver="
    bool flip_up_down = false;     ///< tracker: write with u and d swapped
};

/// Writes a plan in `format` (not automatic). json keeps plan.status ("unknown"
/// if none), plan.soc and plan.makespan, computing them (with each path's last cell
/// as its goal) when absent; lacam pads all paths to the same length; cbsh and
/// tracker trim trailing waits (a path ends when its agent reaches its last cell for
/// good). Throws std::invalid_argument if a path cannot be written in `format`
/// (tracker: a step that is not a wait or a 4-neighbour move; cbsh: an empty path).
std::string write_plan(const Plan& plan, PlanFormat format, const WriteOptions& options = {});

/// The cell of `path` at time t (its last cell after it ends). Requires !path.empty().
inline Cell position_at(const Path& path, std::size_t t) {
    return t < path.size() ? path[t] : path.back();
}
/// The cost of a path to `goal` (docs/formats.md): the first time after which the agent
/// stays at goal forever, i.e. trailing waits at the goal are free. -1 if the path
/// is empty or does not end at goal.
std::int64_t path_cost(const Path& path, Cell goal);
/// The path without its trailing repeats of the last cell (same motion).
Path trim_trailing_waits(Path path);
/// True if the two sets of paths describe the same motion (same cells at every
/// time, with agents staying at their last cell); empty paths equal only empty ones.
bool same_motion(const std::vector<Path>& a, const std::vector<Path>& b);

/// MAPF Tracker helpers. Expands one action string ("3r2dw" -> "rrrddw"); throws
/// InputError (file, line) on characters other than u d l r w and digits, a count of
/// 0 or without a letter, or an expansion over 10^7 steps (a Tracker plan is also
/// rejected when all its strings together expand to over 10^8 steps).
std::string expand_tracker_actions(std::string_view actions, const std::string& file_name,
                                   std::size_t line);
/// Decodes expanded action strings (one per agent) from the starts. Agents without
/// a start (more strings than starts) get an empty path.
std::vector<Path> decode_tracker_actions(const std::vector<std::string>& expanded,
                                         const std::vector<Cell>& starts, bool flip_up_down);
/// Encodes a path as a run-length action string without trailing waits ("rrrddw"
/// -> "3r2d"). Throws std::invalid_argument on a step that is not a unit move.
std::string encode_tracker_actions(const Path& path, bool flip_up_down = false);

}  // namespace mapfv
