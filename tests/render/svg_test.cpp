// hocbs render (library): the SVG is well-formed XML with exactly one <path> per agent,
// animations have one motion per agent and a time counter, violations are marked at
// their cell and time, and large maps stay small and fast.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "audit/validation.hpp"
#include "cbs/search.hpp"
#include "render/svg.hpp"
#include "support/instances.hpp"
#include "xml_check.hpp"

using namespace hocbs;
using hocbs::test::check_xml;

namespace {

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

// The value of attribute `name` in each element that has it, in document order.
std::vector<std::string> attribute_values(const std::string& svg, const std::string& name) {
    std::vector<std::string> out;
    const std::string key = " " + name + "=\"";
    for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
        const std::size_t begin = at + key.size();
        out.push_back(svg.substr(begin, svg.find('"', begin) - begin));
    }
    return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string part; std::getline(in, part, sep);) out.push_back(part);
    return out;
}

std::vector<std::vector<Point>> as_points(const Plan& plan, const Grid& grid) {
    std::vector<std::vector<Point>> out;
    for (const Path& p : plan) {
        out.emplace_back();
        for (Cell c : p) out.back().push_back(grid.point(c));
    }
    return out;
}

Result solved(const Instance& inst) {
    const Result r = solve(inst, *config_from_name(default_variant()), Limits{});
    REQUIRE(r.status == SolveStatus::kOptimal);
    REQUIRE(first_violation(validate_result(inst, r)).empty());
    return r;
}

}  // namespace

TEST_CASE("a static SVG of a solved instance is well-formed XML with one path per agent") {
    for (auto [name, k] :
         {std::pair{"corridor-pocket", 2}, {"warehouse-aisle", 0}, {"swap-2x3", 2}}) {
        if (k == 0) k = count_scen_rows(hocbs::test::instance_path(std::string(name) + ".scen"));
        const Instance inst = hocbs::test::bundled(name, k);
        const Result r = solved(inst);
        const std::string svg = render_svg(inst, as_points(r.plan, inst.grid), {});
        const auto xml = check_xml(svg);
        INFO(name << ": " << xml.error);
        REQUIRE(xml.ok);
        CHECK(xml.root == "svg");
        CHECK(xml.elements.at("path") == k);
        CHECK(xml.elements.at("circle") == k);  // the starts
        CHECK(svg.find("xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
    }
}

TEST_CASE("an instance without a plan has starts and goals but no path element") {
    const Instance inst = hocbs::test::bundled("corridor-pocket", 2);
    SvgOptions options;
    options.animate = true;
    const auto xml = check_xml(render_svg(inst, {}, {}, options));
    REQUIRE(xml.ok);
    CHECK(xml.elements.count("path") == 0);
    CHECK(xml.elements.at("circle") == 2);
    CHECK(xml.elements.count("animateTransform") == 0);
}

TEST_CASE("an animated SVG moves every agent and counts the time steps") {
    const Instance inst = hocbs::test::bundled("corridor-pocket", 2);
    const Result r = solved(inst);
    SvgOptions options;
    options.animate = true;
    const std::string svg = render_svg(inst, as_points(r.plan, inst.grid), {}, options);
    const auto xml = check_xml(svg);
    INFO(xml.error);
    REQUIRE(xml.ok);
    CHECK(xml.elements.at("path") == 2);
    CHECK(xml.elements.at("animateTransform") == 2);
    CHECK(count(svg, "repeatCount=\"indefinite\"") >= 2);
    // One counter text per time step 0..makespan, "t = 0 / M" first.
    for (int t = 0; t <= r.makespan; ++t)
        CHECK(count(svg, ">t = " + std::to_string(t) + " / " + std::to_string(r.makespan) + "<") ==
              1);
    // Self-contained: no script, no external reference.
    CHECK(svg.find("<script") == std::string::npos);
    CHECK(svg.find("href") == std::string::npos);
    // Each agent's keyframes run from keyTime 0 to 1 and its first value is its start.
    const auto motion_start = svg.find("<g id=\"agents\"");
    REQUIRE(motion_start != std::string::npos);
    const std::string agents =
        svg.substr(motion_start, svg.find("</g>", motion_start) - motion_start);
    const auto times = attribute_values(agents, "keyTimes");
    const auto values = attribute_values(agents, "values");
    REQUIRE(times.size() == 2);
    REQUIRE(values.size() == 2);
    for (int a = 0; a < 2; ++a) {
        CHECK(split(times[a], ';').front() == "0");
        CHECK(split(times[a], ';').back() == "1");
        const Point start = inst.grid.point(inst.starts[a]);
        CHECK(split(values[a], ';').front() ==
              std::to_string(start.x) + " " + std::to_string(start.y));
    }
}

TEST_CASE("keyframes of an animation reproduce the cell of every agent at every time") {
    // A plan with straight runs, turns and waits: interpolating linearly between the
    // keyframes must give each cell at its integer time.
    const Instance inst = hocbs::test::make_instance({".....", ".....", "....."},
                                                     {{{0, 0}, {4, 2}}, {{4, 0}, {0, 0}}});
    const std::vector<std::vector<Point>> paths = {
        {{0, 0}, {1, 0}, {2, 0}, {2, 0}, {2, 0}, {2, 1}, {2, 2}, {3, 2}, {4, 2}},
        {{4, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {1, 0}, {0, 0}}};
    SvgOptions options;
    options.animate = true;
    const std::string svg = render_svg(inst, paths, {}, options);
    REQUIRE(check_xml(svg).ok);
    const int cycle = 8 + 2;  // horizon + the hold at the end
    const auto group = svg.find("<g id=\"agents\"");
    REQUIRE(group != std::string::npos);
    const std::string agents = svg.substr(group, svg.find("</g>", group) - group);
    const auto all_times = attribute_values(agents, "keyTimes");
    const auto all_values = attribute_values(agents, "values");
    REQUIRE(all_times.size() == paths.size());
    for (std::size_t a = 0; a < paths.size(); ++a) {
        std::vector<double> times;
        std::vector<Point> values;
        for (const std::string& part : split(all_times[a], ';')) times.push_back(std::stod(part));
        for (const std::string& part : split(all_values[a], ';')) {
            std::stringstream p(part);
            Point q;
            p >> q.x >> q.y;
            values.push_back(q);
        }
        REQUIRE(times.size() == values.size());
        for (int t = 0; t < cycle; ++t) {
            const double f = static_cast<double>(t) / cycle;
            std::size_t j = 0;
            while (j + 1 < times.size() && times[j + 1] <= f + 1e-9) ++j;
            double x = values[j].x, y = values[j].y;
            if (j + 1 < times.size() && f > times[j] + 1e-9) {
                const double u = (f - times[j]) / (times[j + 1] - times[j]);
                x += u * (values[j + 1].x - values[j].x);
                y += u * (values[j + 1].y - values[j].y);
            }
            const Point expect =
                t < static_cast<int>(paths[a].size()) ? paths[a][t] : paths[a].back();
            INFO("agent " << a << " t=" << t);
            CHECK(x == Approx(expect.x).margin(1e-4));
            CHECK(y == Approx(expect.y).margin(1e-4));
        }
    }
}

TEST_CASE("a conflict found by the validator is marked at its cell and time") {
    const Instance inst = hocbs::test::bundled("corridor-pocket", 2);
    // Both agents straight along the corridor: they meet at (3,1) at t=3.
    std::vector<std::vector<Point>> paths(2);
    for (int t = 0; t <= 6; ++t) {
        paths[0].push_back({t, 1});
        paths[1].push_back({6 - t, 1});
    }
    mapfv::Plan plan;
    for (const auto& p : paths) {
        plan.paths.emplace_back();
        for (Point q : p) plan.paths.back().push_back({q.x, q.y});
    }
    mapfv::CheckOptions check;
    check.max_violations = 0;
    const auto marks = marks_from_report(mapfv::check_plan(to_mapfv(inst), plan, check));
    REQUIRE(marks.size() == 1);
    CHECK(marks[0].cells == std::vector<Point>{{3, 1}});
    CHECK(marks[0].time == 3);

    SvgOptions options;
    options.cell_pixels = 40;  // marks are 1.2 cells wide here
    for (bool animate : {false, true}) {
        options.animate = animate;
        const std::string svg = render_svg(inst, paths, marks, options);
        const auto xml = check_xml(svg);
        INFO(xml.error);
        REQUIRE(xml.ok);
        CHECK(xml.elements.at("path") == 2);
        CHECK(svg.find("<g id=\"violations\"") != std::string::npos);
        CHECK(svg.find("x=\"2.9\" y=\"0.9\" width=\"1.2\"") != std::string::npos);
        CHECK(svg.find(">t=3</text>") != std::string::npos);
        CHECK(svg.find("vertex conflict: agents 0 and 1 both at (3,1) at t=3") !=
              std::string::npos);
        // Animated: the mark flashes from t=2 to t=4 of the cycle of 6 + 2 steps.
        if (animate) CHECK(svg.find("keyTimes=\"0;0.25;0.5\"") != std::string::npos);
    }
    options.animate = false;
    options.time = 3;  // at the conflict's time: the agents are drawn on the mark
    const std::string at3 = render_svg(inst, paths, marks, options);
    REQUIRE(check_xml(at3).ok);
    CHECK(count(at3, "transform=\"translate(3 1)\"") == 2);
    CHECK(at3.find(">t = 3 / 6<") != std::string::npos);
}

TEST_CASE("titles and messages are escaped") {
    const Instance inst = hocbs::test::bundled("corridor-pocket", 2);
    SvgOptions options;
    options.title = "a <b> & \"c\" 'd'";
    const std::vector<SvgMark> marks = {{{{0, 1}}, 2, "x < y & z"}};
    const std::string svg = render_svg(inst, {}, marks, options);
    const auto xml = check_xml(svg);
    INFO(xml.error);
    CHECK(xml.ok);
    CHECK(svg.find("a &lt;b&gt; &amp; &quot;c&quot; &apos;d&apos;") != std::string::npos);
}

TEST_CASE("obstacles are merged into rectangles") {
    // A 40x30 map blocked but for one free row: two rectangles, not 1160 cells.
    std::vector<std::string> rows(30, std::string(40, '@'));
    rows[10] = std::string(40, '.');
    const Instance inst = hocbs::test::make_instance(rows, {{{0, 10}, {39, 10}}});
    const std::string svg = render_svg(inst, {}, {});
    REQUIRE(check_xml(svg).ok);
    const auto begin = svg.find("<g id=\"obstacles\"");
    const auto end = svg.find("</g>", begin);
    CHECK(count(svg.substr(begin, end - begin), "<rect") == 2);
    CHECK(svg.find("<rect x=\"0\" y=\"0\" width=\"40\" height=\"10\"/>") != std::string::npos);
    CHECK(svg.find("<rect x=\"0\" y=\"11\" width=\"40\" height=\"19\"/>") != std::string::npos);
}

TEST_CASE("the obstacle rectangles cover exactly the blocked cells") {
    const Instance inst = hocbs::test::make_instance({"@@..@", "@@.@@", "..@@.", "@@@@@", ".@.@."},
                                                     {{{2, 0}, {2, 1}}});
    const std::string svg = render_svg(inst, {}, {});
    std::vector<int> covered(25, 0);
    const auto begin = svg.find("<g id=\"obstacles\"");
    const std::string group = svg.substr(begin, svg.find("</g>", begin) - begin);
    for (std::size_t at = group.find("<rect"); at != std::string::npos;
         at = group.find("<rect", at + 1)) {
        int x0 = 0, y0 = 0, w = 0, h = 0;
        REQUIRE(std::sscanf(group.c_str() + at,
                            "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\"/>", &x0, &y0, &w,
                            &h) == 4);
        for (int y = y0; y < y0 + h; ++y)
            for (int x = x0; x < x0 + w; ++x) ++covered[y * 5 + x];
    }
    for (int c = 0; c < 25; ++c) {
        INFO("cell " << c);
        CHECK(covered[c] == (inst.grid.is_free(c) ? 0 : 1));
    }
}

TEST_CASE("agent colours are distinct and deterministic") {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < 200; ++i) {
        const std::string c = agent_colour(i);
        CHECK(c.size() == 7);
        CHECK(c[0] == '#');
        CHECK(c.find_first_not_of("0123456789abcdef", 1) == std::string::npos);
        seen.insert(c);
    }
    CHECK(seen.size() == 200);
    CHECK(agent_colour(0) == agent_colour(0));
}

TEST_CASE("lak503d (194x194) renders in well under a second into a small file") {
    const std::string root = HOCBS_BENCHMARKS;
    const std::string map = root + "/movingai/maps/lak503d.map";
    const std::string scen = root + "/movingai/scen-cbs2018/lak503dmap-50agents-0.scen";
    if (!std::filesystem::exists(map) || !std::filesystem::exists(scen)) {
        WARN("SKIPPED: " << map << " or " << scen << " not found (see docs/benchmarks.md)");
        return;
    }
    const Instance inst = read_instance(map, scen, 50);
    Limits limits;
    limits.time_s = 120;
    const Result r = solve(inst, *config_from_name(default_variant()), limits);
    REQUIRE(r.status == SolveStatus::kOptimal);
    const auto paths = as_points(r.plan, inst.grid);
    for (bool animate : {false, true}) {
        SvgOptions options;
        options.animate = animate;
        const auto t0 = std::chrono::steady_clock::now();
        const std::string svg = render_svg(inst, paths, {}, options);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const auto xml = check_xml(svg);
        INFO("animate=" << animate << " " << svg.size() << " bytes in " << seconds << " s");
        REQUIRE(xml.ok);
        CHECK(xml.elements.at("path") == 50);
        CHECK(seconds < 0.5);
        CHECK(svg.size() < (animate ? 400'000u : 100'000u));
        CHECK(xml.elements.at("rect") < 1500);  // merged: the map has ~19,000 blocked cells
    }
}
