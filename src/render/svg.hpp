// Pictures of plans: a static or animated SVG of the map, the agents' starts and goals
// (one colour per agent), their paths and the validator's violations, marked at their
// cell and time. Animated SVGs are self-contained SMIL (no script, no external file)
// with a time counter. Obstacles are drawn as run-length merged rectangles, so a
// 194x194 benchmark map stays a small file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mapfv/check.hpp>
#include <mapfv/plan.hpp>

#include "core/instance.hpp"

namespace hocbs {

// One thing to highlight: cells (x, y) and, when known, the time of the violation
// (for a step, the arrival time t of the step t-1 -> t, as in mapfv::Violation).
struct SvgMark {
    std::vector<Point> cells;
    std::optional<int> time;
    std::string message;
};

struct SvgOptions {
    bool animate = false;
    // Static pictures only: also draw every agent where it is at this time.
    std::optional<int> time;
    double seconds_per_step = 0.4;  // animation speed
    // Pixels per cell; 0 picks one so that the longer side is about 800 px (2 to 32).
    double cell_pixels = 0;
    std::string title;           // first footer line, e.g. "corridor-pocket.map, 2 agents"
    std::size_t max_marks = 20;  // more marks are counted in the footer, not drawn
};

// The SVG document (UTF-8 XML). `paths` are in (x, y) and may be empty (no plan) or
// hold one path per agent; cells off the map are drawn where they would be. The
// document has exactly one <path> element per entry of `paths` and no other <path>.
// Requires paths.empty() or paths.size() == instance.num_agents().
std::string render_svg(const Instance& instance, const std::vector<std::vector<Point>>& paths,
                       const std::vector<SvgMark>& marks, const SvgOptions& options = {});

// A validator plan's paths as points.
std::vector<std::vector<Point>> paths_as_points(const mapfv::Plan& plan);
// The report's violations as marks (in report order).
std::vector<SvgMark> marks_from_report(const mapfv::Report& report);

// The colour of agent i of n as "#rrggbb" (evenly spread hues, deterministic).
std::string agent_colour(std::size_t i);

}  // namespace hocbs
