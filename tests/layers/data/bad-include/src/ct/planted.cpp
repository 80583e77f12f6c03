// A planted violation: ct/ is below reasoning/ and must not include it.
#include "ct/search_context.hpp"
#include "reasoning/corridor.hpp"
