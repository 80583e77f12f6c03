// SVG pictures of instances and plans (static, at a time, or animated with SMIL).
#include "render/svg.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace hocbs {

namespace {

// A number with at most 4 decimals, trailing zeros dropped ("1.5", "0.0312", "12").
std::string num(double v) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 4);
    if (ec != std::errc()) return "0";
    std::string s(buf, end);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

// Text content with the five XML special characters escaped.
std::string xml_escape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                // Control characters other than tab/newline are not allowed in XML 1.0.
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n')
                    out += ' ';
                else
                    out += c;
        }
    }
    return out;
}

// Greedy word wrap to lines of at most `width` characters (a longer word gets a line).
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
    std::vector<std::string> lines;
    std::string line;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && text[i] == ' ') ++i;
        std::size_t j = i;
        while (j < text.size() && text[j] != ' ') ++j;
        if (j == i) break;
        const std::string word = text.substr(i, j - i);
        if (!line.empty() && line.size() + 1 + word.size() > width) {
            lines.push_back(line);
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        i = j;
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

// Waypoints of a path: consecutive repeats (waits) dropped, straight runs merged.
std::vector<Point> waypoints(const std::vector<Point>& path) {
    std::vector<Point> dedup;
    for (Point p : path)
        if (dedup.empty() || dedup.back() != p) dedup.push_back(p);
    if (dedup.size() <= 2) return dedup;
    std::vector<Point> out{dedup.front()};
    for (std::size_t i = 1; i + 1 < dedup.size(); ++i) {
        const int dx0 = dedup[i].x - dedup[i - 1].x, dy0 = dedup[i].y - dedup[i - 1].y;
        const int dx1 = dedup[i + 1].x - dedup[i].x, dy1 = dedup[i + 1].y - dedup[i].y;
        if (dx0 != dx1 || dy0 != dy1) out.push_back(dedup[i]);
    }
    out.push_back(dedup.back());
    return out;
}

// "M3 1H6V0L7 2": axis-aligned segments as H/V (coordinates are cell indices; the
// enclosing group shifts them to the cell centres).
std::string path_data(const std::vector<Point>& path) {
    const std::vector<Point> w = waypoints(path);
    std::string d;
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (i == 0) {
            d += "M" + std::to_string(w[i].x) + " " + std::to_string(w[i].y);
        } else if (w[i].y == w[i - 1].y) {
            d += "H" + std::to_string(w[i].x);
        } else if (w[i].x == w[i - 1].x) {
            d += "V" + std::to_string(w[i].y);
        } else {
            d += "L" + std::to_string(w[i].x) + " " + std::to_string(w[i].y);
        }
    }
    return d;
}

Point at(const std::vector<Point>& path, int t) {
    return t < static_cast<int>(path.size()) ? path[t] : path.back();
}

// Obstacles as rectangles: each row's runs of blocked cells, and a run that repeats
// exactly in the next row extends the rectangle downwards.
void append_obstacles(std::string& out, const Grid& grid) {
    struct Open {
        int x0, x1, y0;
    };
    auto emit = [&](const Open& r, int y_end) {
        out += "<rect x=\"" + std::to_string(r.x0) + "\" y=\"" + std::to_string(r.y0) +
               "\" width=\"" + std::to_string(r.x1 - r.x0) + "\" height=\"" +
               std::to_string(y_end - r.y0) + "\"/>\n";
    };
    std::vector<Open> open, next;
    for (int y = 0; y < grid.height(); ++y) {
        next.clear();
        std::size_t k = 0;  // open is sorted by x0
        for (int x = 0; x < grid.width();) {
            if (grid.is_free(Point{x, y})) {
                ++x;
                continue;
            }
            const int x0 = x;
            while (x < grid.width() && !grid.is_free(Point{x, y})) ++x;
            while (k < open.size() && open[k].x0 < x0) emit(open[k++], y);
            if (k < open.size() && open[k].x0 == x0 && open[k].x1 == x) {
                next.push_back(open[k++]);
            } else {
                next.push_back({x0, x, y});
            }
        }
        while (k < open.size()) emit(open[k++], y);
        std::swap(open, next);
    }
    for (const Open& r : open) emit(r, grid.height());
}

// A fraction of the animation cycle for keyTimes (7 significant digits, so that the
// times of long plans stay distinct).
std::string key(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", v);
    return buf;
}

// A discrete SMIL visibility animation: visible during [from, to) of a cycle of
// length 1 (fractions), hidden otherwise. "" when always visible.
std::string visibility_animation(double from, double to, const std::string& dur) {
    from = std::clamp(from, 0.0, 1.0);
    to = std::clamp(to, 0.0, 1.0);
    if (from <= 0 && to >= 1) return "";
    std::string values, times;
    if (from <= 0) {
        values = "visible;hidden";
        times = "0;" + key(to);
    } else if (to >= 1) {
        values = "hidden;visible";
        times = "0;" + key(from);
    } else {
        values = "hidden;visible;hidden";
        times = "0;" + key(from) + ";" + key(to);
    }
    return "<animate attributeName=\"visibility\" calcMode=\"discrete\" values=\"" + values +
           "\" keyTimes=\"" + times + "\" dur=\"" + dur + "\" repeatCount=\"indefinite\"/>";
}

}  // namespace

std::string agent_colour(std::size_t i) {
    // Hues by the golden angle; brightness alternates so that neighbours in hue differ.
    const double h = std::fmod(static_cast<double>(i) * 0.618033988749895, 1.0) * 6.0;
    const double s = 0.85, v = (i % 2 == 0) ? 0.88 : 0.62;
    const int sector = static_cast<int>(h) % 6;
    const double f = h - std::floor(h);
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double r = v, g = t, b = p;
    switch (sector) {
        case 0:
            r = v;
            g = t;
            b = p;
            break;
        case 1:
            r = q;
            g = v;
            b = p;
            break;
        case 2:
            r = p;
            g = v;
            b = t;
            break;
        case 3:
            r = p;
            g = q;
            b = v;
            break;
        case 4:
            r = t;
            g = p;
            b = v;
            break;
        default:
            r = v;
            g = p;
            b = q;
            break;
    }
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround(r * 255)),
                  static_cast<int>(std::lround(g * 255)), static_cast<int>(std::lround(b * 255)));
    return buf;
}

std::vector<std::vector<Point>> paths_as_points(const mapfv::Plan& plan) {
    std::vector<std::vector<Point>> out;
    out.reserve(plan.paths.size());
    for (const mapfv::Path& p : plan.paths) {
        std::vector<Point> q;
        q.reserve(p.size());
        for (const mapfv::Cell& c : p) q.push_back({c.x, c.y});
        out.push_back(std::move(q));
    }
    return out;
}

std::vector<SvgMark> marks_from_report(const mapfv::Report& report) {
    std::vector<SvgMark> out;
    for (const mapfv::Violation& v : report.violations) {
        SvgMark m;
        for (const mapfv::Cell& c : v.cells) m.cells.push_back({c.x, c.y});
        if (v.time) m.time = static_cast<int>(*v.time);
        m.message = v.message;
        out.push_back(std::move(m));
    }
    return out;
}

namespace {

// Everything the parts of a picture share: sizes in cell units, the time frame of an
// animation, what is drawn, and the caption's lines.
struct Layout {
    int W = 0, H = 0;
    double px = 0;    // pixels per cell
    double unit = 0;  // one pixel in cell units
    double margin = 0, font = 0, line_h = 0;
    int horizon = 0;  // the last time any path moves
    bool animate = false, at_time = false, counter = false;
    std::vector<std::pair<std::string, bool>> footer;  // caption lines, is a violation
    double vx = 0, vy = 0, vw = 0, vh = 0;             // the view box
    // Marker sizes: a fraction of a cell, but never below a few pixels on large maps.
    double path_w = 0, start_r = 0, goal_s = 0, goal_w = 0, agent_r = 0, agent_w = 0;
    double mark_s = 0, mark_w = 0;
    double cycle_steps = 0;  // an animation's length in steps, the final hold included
    std::string dur;         // ... in seconds, as SMIL writes it
};

Layout make_layout(const Instance& inst, const std::vector<std::vector<Point>>& paths,
                   const std::vector<SvgMark>& marks, const SvgOptions& options) {
    Layout L;
    const Grid& grid = inst.grid;
    L.W = grid.width();
    L.H = grid.height();
    L.px = options.cell_pixels > 0 ? options.cell_pixels
                                   : std::clamp(800.0 / std::max(L.W, L.H), 2.0, 32.0);
    L.unit = 1.0 / L.px;
    L.margin = 6 * L.unit;
    const double font_px = 12;
    L.font = font_px * L.unit;
    L.line_h = 1.35 * L.font;

    for (const auto& p : paths) L.horizon = std::max(L.horizon, static_cast<int>(p.size()) - 1);
    L.animate = options.animate && !paths.empty();
    L.at_time = !L.animate && options.time.has_value();
    L.counter = L.animate || L.at_time;

    // Footer text: the title, then the marks' messages.
    const double width_px = L.W * L.px + 12;
    const std::size_t chars =
        std::max<std::size_t>(12, static_cast<std::size_t>(width_px / (0.56 * font_px)));
    for (const std::string& l : wrap(options.title, chars)) L.footer.emplace_back(l, false);
    const std::size_t listed = std::min<std::size_t>(marks.size(), 3);
    for (std::size_t i = 0; i < listed; ++i)
        for (const std::string& l : wrap(marks[i].message, chars)) L.footer.emplace_back(l, true);
    if (marks.size() > listed)
        L.footer.emplace_back("and " + std::to_string(marks.size() - listed) + " more violations",
                              true);

    const double header_h = L.counter ? L.line_h + 2 * L.unit : 0;
    const double footer_h = L.footer.empty() ? 0 : L.footer.size() * L.line_h + 4 * L.unit;
    L.vx = -L.margin;
    L.vy = -L.margin - header_h;
    L.vw = L.W + 2 * L.margin;
    L.vh = L.H + 2 * L.margin + header_h + footer_h;

    L.path_w = std::max(0.22, 1.6 * L.unit);
    L.start_r = std::max(0.3, 2.2 * L.unit);
    L.goal_s = std::max(0.62, 5.0 * L.unit);
    L.goal_w = std::max(0.12, 1.1 * L.unit);
    L.agent_r = std::max(0.4, 3.2 * L.unit);
    L.agent_w = std::max(0.06, 0.8 * L.unit);
    L.mark_s = std::max(1.2, 11.0 * L.unit);
    L.mark_w = std::max(0.1, 1.6 * L.unit);

    const int hold = 2;  // steps the last frame stays before the animation restarts
    L.cycle_steps = L.horizon + hold;
    L.dur = num(L.cycle_steps * options.seconds_per_step) + "s";
    return L;
}

// The document, the background, the cell grid and the obstacles.
void append_map(std::string& out, const Grid& grid, const Layout& L, const SvgOptions& options) {
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
           num(std::round(L.vw * L.px)) + "\" height=\"" + num(std::round(L.vh * L.px)) +
           "\" viewBox=\"" + num(L.vx) + " " + num(L.vy) + " " + num(L.vw) + " " + num(L.vh) +
           "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"" + num(L.font) +
           "\">\n";
    out +=
        "<title>" + xml_escape(options.title.empty() ? "hocbs plan" : options.title) + "</title>\n";
    out += "<rect x=\"" + num(L.vx) + "\" y=\"" + num(L.vy) + "\" width=\"" + num(L.vw) +
           "\" height=\"" + num(L.vh) + "\" fill=\"#ffffff\"/>\n";
    out += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(L.W) + "\" height=\"" +
           std::to_string(L.H) + "\" fill=\"#f3f3f0\"/>\n";
    if (L.px >= 8) {  // cell grid lines, only where cells are big enough to see them
        out += "<g stroke=\"#d8d8d2\" stroke-width=\"" + num(L.unit) + "\">\n";
        for (int x = 1; x < L.W; ++x)
            out += "<line x1=\"" + std::to_string(x) + "\" y1=\"0\" x2=\"" + std::to_string(x) +
                   "\" y2=\"" + std::to_string(L.H) + "\"/>\n";
        for (int y = 1; y < L.H; ++y)
            out += "<line x1=\"0\" y1=\"" + std::to_string(y) + "\" x2=\"" + std::to_string(L.W) +
                   "\" y2=\"" + std::to_string(y) + "\"/>\n";
        out += "</g>\n";
    }
    out += "<g id=\"obstacles\" fill=\"#3c3c44\" shape-rendering=\"crispEdges\">\n";
    append_obstacles(out, grid);
    out += "</g>\n";
}

// Paths, goals, starts (cell indices shifted to the cell centres).
void append_plan(std::string& out, const Instance& inst,
                 const std::vector<std::vector<Point>>& paths, const Layout& L) {
    const Grid& grid = inst.grid;
    out += "<g transform=\"translate(0.5 0.5)\">\n";
    out += "<g id=\"paths\" fill=\"none\" stroke-width=\"" + num(L.path_w) +
           "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" stroke-opacity=\"0.8\">\n";
    // Each path is shifted by a small per-agent offset so that paths sharing cells stay
    // side by side instead of hiding each other.
    for (std::size_t i = 0; i < paths.size(); ++i) {
        static constexpr double kShift[5] = {0, 0.09, -0.09, 0.18, -0.18};
        const double shift = paths.size() > 1 ? kShift[i % 5] : 0.0;
        out += "<path stroke=\"" + agent_colour(i) + "\" d=\"" + path_data(paths[i]) + "\"";
        if (shift != 0) out += " transform=\"translate(" + num(shift) + " " + num(shift) + ")\"";
        out += "/>\n";
    }
    out += "</g>\n<g id=\"goals\" fill=\"none\" stroke-width=\"" + num(L.goal_w) + "\">\n";
    for (std::size_t i = 0; i < inst.goals.size(); ++i) {
        const Point g = grid.point(inst.goals[i]);
        out += "<rect x=\"" + num(g.x - L.goal_s / 2) + "\" y=\"" + num(g.y - L.goal_s / 2) +
               "\" width=\"" + num(L.goal_s) + "\" height=\"" + num(L.goal_s) + "\" stroke=\"" +
               agent_colour(i) + "\"/>\n";
    }
    out += "</g>\n<g id=\"starts\">\n";
    for (std::size_t i = 0; i < inst.starts.size(); ++i) {
        const Point s = grid.point(inst.starts[i]);
        out += "<circle cx=\"" + std::to_string(s.x) + "\" cy=\"" + std::to_string(s.y) +
               "\" r=\"" + num(L.start_r) + "\" fill=\"" + agent_colour(i) + "\"/>\n";
    }
    out += "</g>\n</g>\n";
}

// Violations: a red square per cell, labelled with the time.
void append_marks(std::string& out, const std::vector<SvgMark>& marks, const Layout& L,
                  const SvgOptions& options) {
    if (!marks.empty()) {
        out += "<g id=\"violations\" stroke=\"#d00000\" stroke-width=\"" + num(L.mark_w) + "\">\n";
        const std::size_t drawn = std::min(marks.size(), options.max_marks);
        for (std::size_t m = 0; m < drawn; ++m) {
            const SvgMark& mark = marks[m];
            const bool now = !L.at_time || (mark.time && *mark.time == *options.time);
            std::string anim;
            if (L.animate && mark.time)
                anim = visibility_animation((*mark.time - 1.0) / L.cycle_steps,
                                            (*mark.time + 1.0) / L.cycle_steps, L.dur);
            // A group per mark, its message as the tooltip of the marked cells.
            out += "<g><title>" + xml_escape(mark.message) + "</title>\n";
            for (const Point c : mark.cells) {
                const double x = c.x + 0.5 - L.mark_s / 2, y = c.y + 0.5 - L.mark_s / 2;
                const std::string geometry = "x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" +
                                             num(L.mark_s) + "\" height=\"" + num(L.mark_s) + "\"";
                out += "<rect " + geometry + " fill=\"none\"/>\n";
                if (now) {
                    out += "<rect " + geometry + " fill=\"#ff2020\" fill-opacity=\"0.45\"";
                    out += anim.empty() ? "/>\n" : ">" + anim + "</rect>\n";
                }
            }
            if (mark.time && !mark.cells.empty()) {
                const Point c = mark.cells.front();
                out += "<text x=\"" + num(c.x + 0.5 + L.mark_s / 2 + 2 * L.unit) + "\" y=\"" +
                       num(c.y + 0.5 - L.mark_s / 2) +
                       "\" dominant-baseline=\"hanging\" fill=\"#d00000\" stroke=\"#ffffff\" "
                       "stroke-width=\"" +
                       num(2 * L.unit) + "\" paint-order=\"stroke\" font-weight=\"bold\">t=" +
                       std::to_string(*mark.time) + "</text>\n";
            }
            out += "</g>\n";
        }
        out += "</g>\n";
    }
}

// The agents themselves: at one time, or moving.
void append_agents(std::string& out, const std::vector<std::vector<Point>>& paths, const Layout& L,
                   const SvgOptions& options) {
    if ((L.animate || L.at_time) && !paths.empty()) {
        out +=
            "<g id=\"agents\" transform=\"translate(0.5 0.5)\" stroke=\"#ffffff\" "
            "stroke-width=\"" +
            num(L.agent_w) + "\">\n";
        for (std::size_t i = 0; i < paths.size(); ++i) {
            if (paths[i].empty()) continue;
            const Point p0 = at(paths[i], L.at_time ? *options.time : 0);
            out += "<circle r=\"" + num(L.agent_r) + "\" fill=\"" + agent_colour(i) +
                   "\" transform=\"translate(" + std::to_string(p0.x) + " " + std::to_string(p0.y) +
                   ")\"";
            if (!L.animate) {
                out += "/>\n";
                continue;
            }
            // Keyframes only where the motion changes; linear interpolation in between
            // passes through every cell at its integer time.
            const std::vector<Point>& p = paths[i];
            const int last = static_cast<int>(p.size()) - 1;
            std::string times, values;
            for (int t = 0; t <= last; ++t) {
                if (t > 0 && t < last) {
                    const int dx0 = p[t].x - p[t - 1].x, dy0 = p[t].y - p[t - 1].y;
                    const int dx1 = p[t + 1].x - p[t].x, dy1 = p[t + 1].y - p[t].y;
                    if (dx0 == dx1 && dy0 == dy1) continue;
                }
                times += (times.empty() ? "" : ";") + key(t / L.cycle_steps);
                values += (values.empty() ? "" : ";") + std::to_string(p[t].x) + " " +
                          std::to_string(p[t].y);
            }
            times += ";1";
            values += ";" + std::to_string(p[last].x) + " " + std::to_string(p[last].y);
            out +=
                "><animateTransform attributeName=\"transform\" type=\"translate\" "
                "calcMode=\"linear\" dur=\"" +
                L.dur + "\" repeatCount=\"indefinite\" keyTimes=\"" + times + "\" values=\"" +
                values + "\"/></circle>\n";
        }
        out += "</g>\n";
    }
}

// The time counter.
void append_clock(std::string& out, const Layout& L, const SvgOptions& options) {
    if (L.counter) {
        const std::string pos = "x=\"0\" y=\"" + num(-L.margin - 2 * L.unit) + "\"";
        out += "<g id=\"clock\" fill=\"#202020\" font-weight=\"bold\">\n";
        if (L.at_time) {
            out += "<text " + pos + ">t = " + std::to_string(*options.time) + " / " +
                   std::to_string(L.horizon) + "</text>\n";
        } else {
            for (int t = 0; t <= L.horizon; ++t) {
                const double from = t == 0 ? 0.0 : t / L.cycle_steps;
                const double to = t == L.horizon ? 1.0 : (t + 1) / L.cycle_steps;
                out += "<text " + pos + (t == 0 ? "" : " visibility=\"hidden\"") +
                       ">t = " + std::to_string(t) + " / " + std::to_string(L.horizon) +
                       visibility_animation(from, to, L.dur) + "</text>\n";
            }
        }
        out += "</g>\n";
    }
}

// The caption: the title and the first violations' messages.
void append_caption(std::string& out, const Layout& L) {
    if (!L.footer.empty()) {
        out += "<g id=\"caption\">\n";
        double y = L.H + L.margin + L.line_h - 0.3 * L.font;
        for (const auto& [line, violation] : L.footer) {
            out += "<text x=\"0\" y=\"" + num(y) + "\" fill=\"" +
                   (violation ? "#c00000" : "#202020") + "\">" + xml_escape(line) + "</text>\n";
            y += L.line_h;
        }
        out += "</g>\n";
    }
}

}  // namespace

std::string render_svg(const Instance& inst, const std::vector<std::vector<Point>>& paths,
                       const std::vector<SvgMark>& marks, const SvgOptions& options) {
    const Layout L = make_layout(inst, paths, marks, options);
    std::string out;
    out.reserve(4096 + static_cast<std::size_t>(L.W) * L.H / 4 + paths.size() * 256);
    append_map(out, inst.grid, L, options);
    append_plan(out, inst, paths, L);
    append_marks(out, marks, L, options);
    append_agents(out, paths, L, options);
    append_clock(out, L, options);
    append_caption(out, L);
    out += "</svg>\n";
    return out;
}

}  // namespace hocbs
