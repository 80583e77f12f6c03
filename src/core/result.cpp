// Names of the solve statuses, as the result files and the CLI print them.
#include "core/result.hpp"

namespace hocbs {

const char* to_string(SolveStatus s) {
    switch (s) {
        case SolveStatus::kOptimal:
            return "optimal";
        case SolveStatus::kTimeout:
            return "timeout";
        case SolveStatus::kNodeLimit:
            return "node_limit";
        case SolveStatus::kMemoryLimit:
            return "memory_limit";
        case SolveStatus::kInfeasible:
            return "infeasible";
    }
    return "?";
}

}  // namespace hocbs
