// Test helper: the root CT node of an instance under a variant, with its conflicts
// classified, and the search context that made it (for calling the reasoning and
// splitting functions directly).
#pragma once

#include <memory>
#include <string>

#include "cbs/classify.hpp"
#include "ct/search_context.hpp"

namespace hocbs::test {

struct Root {
    DistanceTable distances;
    SolverConfig config;
    Limits limits;
    Stats stats;
    std::unique_ptr<SearchContext> ctx;
    std::unique_ptr<CTNode> node;
};

// Null when some agent has no path under `constraints`.
inline std::unique_ptr<Root> classified_root(const Instance& inst, const std::string& variant,
                                             const std::vector<Constraint>& constraints = {}) {
    auto r = std::make_unique<Root>();
    r->distances = DistanceTable(inst);
    r->config = *config_from_name(variant);
    r->ctx = std::make_unique<SearchContext>(inst, r->distances, r->config, r->limits, r->stats);
    r->node = r->ctx->make_root(constraints);
    if (!r->node) return nullptr;
    classify_conflicts(*r->ctx, *r->node);
    return r;
}

}  // namespace hocbs::test
