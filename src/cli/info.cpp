// `hocbs info`: loads an instance and prints its summary (size, free cells, agents,
// the lower bound = sum of individual shortest-path distances).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "core/distance_table.hpp"
#include "io/movingai.hpp"

namespace hocbs::cli {

namespace {
struct InfoOptions {
    std::string map;
    std::string scen;
    int k = 0;
    std::string blocked = MapReadOptions{}.blocked;
};
}  // namespace

Action add_info(CLI::App& app) {
    auto opt = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand("info", "Load an instance and print its summary");
    sub->add_option("-m,--map", opt->map, "MovingAI .map file")->required();
    sub->add_option("-a,--agents", opt->scen, "MovingAI .scen file")->required();
    add_whole(sub, "-k,--num-agents", opt->k, "Number of agents (the first k rows)", agents_range())
        ->required();
    sub->add_option("--blocked", opt->blocked, "Map characters that are obstacles")
        ->capture_default_str();
    return [opt] {
        const Instance instance =
            read_instance(opt->map, opt->scen, opt->k, MapReadOptions{opt->blocked});
        const DistanceTable dist(instance);
        std::cout << "map " << opt->map << ": " << instance.grid.width() << "x"
                  << instance.grid.height() << ", " << instance.grid.num_free() << " free cells\n";
        std::cout << "agents: " << instance.num_agents() << " (from " << opt->scen << ")\n";
        if (const int a = dist.first_unreachable_agent(); a >= 0) {
            std::cout << "lower bound: none, the goal of agent " << a
                      << " is unreachable from its start (infeasible)\n";
            return kExitInfeasible;
        }
        std::cout << "lower bound (sum of individual shortest paths): " << dist.sum_of_distances()
                  << '\n';
        return kExitOk;
    };
}

}  // namespace hocbs::cli
