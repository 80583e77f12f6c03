// Test helpers: instances from compact text, the bundled instances, and random
// tiny instances for property tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/instance.hpp"
#include "io/movingai.hpp"

namespace hocbs::test {

// rows: '.' free, '@' blocked; agents: (start, goal) pairs in (x, y).
inline Instance make_instance(const std::vector<std::string>& rows,
                              const std::vector<std::pair<Point, Point>>& agents) {
    std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                       std::to_string(rows.front().size()) + "\nmap\n";
    for (const std::string& r : rows) text += r + "\n";
    Instance inst;
    inst.grid = parse_map(text, "test.map");
    for (auto [s, g] : agents) {
        inst.starts.push_back(inst.grid.cell(s));
        inst.goals.push_back(inst.grid.cell(g));
    }
    return inst;
}

inline std::string instance_path(const std::string& name) {
    return std::string(HOCBS_SOURCE_DIR) + "/instances/" + name;
}

inline Instance bundled(const std::string& name, int k) {
    return read_instance(instance_path(name + ".map"), instance_path(name + ".scen"), k);
}

}  // namespace hocbs::test
