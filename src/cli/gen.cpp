// `hocbs gen`: writes a generated instance as PREFIX.map + PREFIX.scen (gen/generators.hpp).
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "gen/generators.hpp"
#include "io/movingai.hpp"

namespace hocbs::cli {

namespace {

struct GenOptions {
    gen::RandomGridParams random;
    gen::EmptyGridParams empty;
    gen::WarehouseParams warehouse;
    gen::CorridorParams corridor;
    std::uint64_t seed = 1;
    std::string prefix;
    std::string map, scen;  // instead of PREFIX.map / PREFIX.scen
    bool quiet = false;
};

// The generators' limits (generators.cpp checks them again, for the library API).
constexpr std::uint64_t kMaxSide = 4096;
WholeRange side(int min = 1) { return {min, kMaxSide, "cells"}; }

void common(CLI::App* sub, GenOptions& o, int& agents) {
    add_whole(sub, "-k,--agents", agents, "Number of agents", agents_range())
        ->capture_default_str();
    add_whole(sub, "--seed", o.seed,
              "Seed (same parameters and seed: same instance on every platform)", seed_range())
        ->capture_default_str();
    CLI::Option* prefix =
        sub->add_option("-o,--output", o.prefix, "Writes PREFIX.map and PREFIX.scen");
    CLI::Option* map =
        sub->add_option("--map", o.map, "Write the map to this file (with --scen, instead of -o)");
    CLI::Option* scen =
        sub->add_option("--scen", o.scen, "Write the scenario to this file (with --map)");
    map->needs(scen)->excludes(prefix);
    scen->needs(map)->excludes(prefix);
    sub->add_flag("-q,--quiet", o.quiet, "Print nothing on stdout");
}

}  // namespace

Action add_gen(CLI::App& app) {
    auto o = std::make_shared<GenOptions>();
    CLI::App* gen = app.add_subcommand(
        "gen", "Generate an instance (MovingAI .map + .scen): random, empty, warehouse, corridor");
    gen->require_subcommand(1);

    CLI::App* random = gen->add_subcommand(
        "random",
        "Random grid with an obstacle ratio; agents only in its largest connected component");
    add_whole(random, "--width", o->random.width, "Grid width", side())->capture_default_str();
    add_whole(random, "--height", o->random.height, "Grid height", side())->capture_default_str();
    add_real(random, "--obstacles", o->random.obstacles,
             "Fraction of blocked cells: round(ratio x cells) of them, halves up",
             {0, 1, false, "", true})
        ->capture_default_str();
    common(random, *o, o->random.agents);

    CLI::App* empty = gen->add_subcommand("empty", "Grid without obstacles");
    add_whole(empty, "--width", o->empty.width, "Grid width", side())->capture_default_str();
    add_whole(empty, "--height", o->empty.height, "Grid height", side())->capture_default_str();
    common(empty, *o, o->empty.agents);

    CLI::App* wh = gen->add_subcommand("warehouse",
                                       "Warehouse: shelf blocks and aisles; agents from the left "
                                       "side columns to the right or back "
                                       "(defaults: the 79x31 map of the CBS papers)");
    add_whole(wh, "--side-columns", o->warehouse.side_columns, "Free columns on each side", side())
        ->capture_default_str();
    add_whole(wh, "--shelf-columns", o->warehouse.shelf_columns, "Shelf blocks per row", side())
        ->capture_default_str();
    add_whole(wh, "--shelf-rows", o->warehouse.shelf_rows, "Rows of shelf blocks", side())
        ->capture_default_str();
    add_whole(wh, "--shelf-length", o->warehouse.shelf_length, "Horizontal cells per shelf block",
              side())
        ->capture_default_str();
    add_whole(wh, "--shelf-depth", o->warehouse.shelf_depth, "Vertical cells per shelf block",
              side())
        ->capture_default_str();
    add_whole(wh, "--aisle", o->warehouse.aisle, "Aisle width", side())->capture_default_str();
    common(wh, *o, o->warehouse.agents);

    CLI::App* corr = gen->add_subcommand(
        "corridor",
        "One-cell corridor with side pockets; agents cross it in both directions (head-on stress)");
    add_whole(corr, "--length", o->corridor.length, "Corridor length", side(2))
        ->capture_default_str();
    add_whole(corr, "--pocket-every", o->corridor.pocket_every, "A pocket every this many columns",
              side())
        ->capture_default_str();
    add_whole(corr, "--pocket-depth", o->corridor.pocket_depth, "Cells per pocket", side(0))
        ->capture_default_str();
    add_whole(corr, "--end-zone", o->corridor.end_zone,
              "Columns at each end for starts/goals (0: length/3)", side(0))
        ->capture_default_str();
    common(corr, *o, o->corridor.agents);

    return [o, random, empty, wh, corr] {
        Instance inst;
        std::string name;
        try {
            if (random->parsed()) {
                inst = gen::generate_random(o->random, o->seed);
                name = gen::instance_name(o->random, o->seed);
            } else if (empty->parsed()) {
                inst = gen::generate_empty(o->empty, o->seed);
                name = gen::instance_name(o->empty, o->seed);
            } else if (wh->parsed()) {
                inst = gen::generate_warehouse(o->warehouse, o->seed);
                name = gen::instance_name(o->warehouse, o->seed);
            } else {
                inst = gen::generate_corridor(o->corridor, o->seed);
                name = gen::instance_name(o->corridor, o->seed);
            }
        } catch (const std::invalid_argument& e) {
            std::cerr << "hocbs: gen " << e.what() << '\n';
            return kExitBadInput;
        }
        if (o->prefix.empty() && o->map.empty()) {
            std::cerr << "hocbs: gen: give -o PREFIX (or --map FILE --scen FILE)\n";
            return kExitBadInput;
        }
        const std::string map = o->map.empty() ? o->prefix + ".map" : o->map;
        const std::string scen = o->scen.empty() ? o->prefix + ".scen" : o->scen;
        for (const std::string& file : {map, scen}) {
            const std::filesystem::path parent = std::filesystem::path(file).parent_path();
            std::error_code ec;
            if (!parent.empty()) std::filesystem::create_directories(parent, ec);
        }
        write_instance(inst, map, scen);
        if (!o->quiet)
            std::cout << name << ": " << inst.grid.width() << "x" << inst.grid.height() << ", "
                      << inst.grid.num_free() << " free cells, " << inst.num_agents()
                      << " agents -> " << map << ", " << scen << '\n';
        return kExitOk;
    };
}

}  // namespace hocbs::cli
