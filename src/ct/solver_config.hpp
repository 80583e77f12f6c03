// Solver configuration as a value, and the one table of named variants. Names follow
// the paper: a base (CBS, ICBS, CG, DG, WDG) and an optional suffix of enhancements,
// "+h" head-on (this paper), "+r" rectangle, "+c" corridor, "+t" target reasoning,
// written in that order (e.g. "WDG+hr", "CG+h", "WDG+hrct").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hocbs {

enum class Heuristic : std::uint8_t { kNone, kCG, kDG, kWDG };

// Condition (3) of Section 3.1 by replanning, or the Section 3.3 acceleration
// (agents without constraints skip the replanning on 4-neighbour grids).
enum class HeadOnIdentification : std::uint8_t { kAccelerated, kFull };

// Reproductions of printed variants that lose solutions: never the default, marked
// unsafe in every output; the property tests use them to show the checks have teeth.
enum class UnsafeSplit : std::uint8_t {
    kNone,
    kHeadOnVertexAsPrinted,         // Lemma 4's C_3 exactly as printed (v_post)
    kVertexWithoutAdditionalNodes,  // the paper's last sentence: no N_i2 / N_j2
    kDroppedConstraint,             // a deliberately broken CBS split (test only)
    kRectangleUnguarded,            // rectangle split {B_1} | {B_2} at entrances after t = 0
};

struct SolverConfig {
    bool prioritize_conflicts = false;  // ICBS: cardinal > semi-cardinal > non-cardinal
    Heuristic heuristic = Heuristic::kNone;
    bool head_on = false;
    bool rectangle = false;
    bool corridor = false;
    bool target = false;
    // Bypass (Boyarski et al. 2015, part of ICBS): a child with the parent's cost and
    // fewer pairs of agents in conflict gives its paths to the parent instead of being
    // added (and the parent is split again, in the same expansion). On for the
    // ICBS family (ICBS, CG, DG, WDG, as in CBSH2-RTC); "!no-bp" turns it off, "!bp"
    // turns it on for CBS.
    bool bypass = false;
    // The open list interleaves two orders that differ only in the last tie among
    // nodes of equal f, conflicts and h (oldest first; newest first along its own
    // line). Both pop least-f nodes, so optimality is unaffected; it hedges against
    // plateaus where one order wanders (docs/RESULTS.md). "!one-order" keeps only the
    // oldest-first order.
    bool interleaved_open = true;
    // Rectangle reasoning also on segments that enter after time 0 with the agent off
    // schedule (with the entrance guard, up to four children; tag "!rect-late"; late
    // entrances on schedule split in two without it). Off by default: on movingai-100
    // the extra children cost more nodes than the rectangles save (docs/RESULTS.md).
    bool rectangle_late_entrances = false;
    // Only cardinal rectangles (both exits beyond the box, tag "!rect-cardinal"); by
    // default semi- and non-cardinal rectangles are used too, as in CBSH.
    bool rectangle_cardinal_only = false;
    // Generalised rectangles (reasoning/generalised_rectangle.hpp): areas of any shape
    // where both agents' start distances agree, with the crossing condition checked by
    // search; tried on vertex conflicts still non-cardinal after rectangle reasoning.
    // Tag "!gr" (with +r).
    bool generalised_rectangle = false;
    // The box rectangles of reasoning/rectangle.hpp (with +r). Tag "!no-box" (with
    // "!gr"): generalised rectangles only, as CBSH2-RTC's GR strategy (an experiment).
    bool box_rectangles = true;
    // Ties between CT nodes of equal f, and bypasses, count the pairs of agents in
    // conflict (as CBSH2-RTC); tag "!count-conflicts": the conflicts themselves.
    bool count_conflict_pairs = true;
    // Corridor reasoning also on pseudo-corridors (CBSH2-RTC's name): a swap-like
    // meeting of two agents whose MDDs are single cells around the conflict, split as a
    // corridor of no cells on the edge they cross (reasoning/corridor.hpp). On with
    // "+c" as in CBSH2-RTC's default; tag "!no-pseudo" turns it off.
    bool pseudo_corridor = true;
    // The exact feasibility test before the search (core/feasibility.hpp): an
    // instance without a solution is answered at once with the reason. Tag
    // "!no-feasibility" turns it off (the search then runs until a limit, as CBS does).
    bool feasibility_test = true;
    // Conflict order with the head-on technique and target or corridor reasoning (which
    // the paper does not combine): a cardinal conflict that symmetry reasoning
    // recognised (target, corridor, rectangle) goes first, then the paper's order
    // (head-on, semi-head-on, other cardinal, ...). Set by the parser for "+h" with "+c"
    // or "+t"; "!headon-first" keeps the paper's order, head-on first (docs/RESULTS.md).
    // "+h" and "+hr" always use the paper's order.
    bool reasoning_first = false;
    // Ties between conflicts of the same class and kind, which ICBS leaves open (the
    // paper: CBS "chooses a conflict randomly"; CBSH2-RTC picks at random): by default a
    // fixed pseudo-random order, a hash of the conflict's agents and cells mixed with
    // Limits::seed, so node counts stay deterministic. Tag "!earliest": the earliest
    // conflict first (the order before; on open maps with bypass it makes long
    // plateaus: docs/RESULTS.md).
    bool earliest_conflict_first = false;
    HeadOnIdentification head_on_identification = HeadOnIdentification::kAccelerated;
    UnsafeSplit unsafe = UnsafeSplit::kNone;
    // Node limit of WDG's two-agent CBS; past it, the sub-search's lower bound is the
    // edge weight (still admissible), and the pair is not searched again below that CT
    // node (the bound is inherited). Tag "!pair-nodes=N".
    int wdg_pair_node_limit = 32;

    bool is_unsafe() const { return unsafe != UnsafeSplit::kNone; }
    // The canonical variant name ("ICBS", "WDG+hr", ...), with an "!unsafe:..." tag for
    // reproductions and "!full-id" when head-on identification is forced to full.
    std::string name() const;
    bool operator==(const SolverConfig&) const = default;
};

// Parses a variant name (docs/solver.md): a base (CBS, ICBS, CG, DG, WDG), optionally
// "+" and suffix letters (h, r, c, t, in any order), then tags: "!no-bp", "!bp",
// "!one-order", "!earliest", "!rect-late", "!rect-cardinal", "!gr", "!count-conflicts",
// "!headon-first",
// "!no-pseudo", "!no-feasibility", "!pair-nodes=N", "!full-id" and the unsafe
// reproductions "!unsafe:lemma4-as-printed", "!unsafe:no-additional-nodes",
// "!unsafe:rectangle-unguarded", "!unsafe:dropped-constraint". nullopt if it is not a
// variant, with the reason in *why (which part it rejected) when why is given.
std::optional<SolverConfig> config_from_name(std::string_view name, std::string* why = nullptr);

// The variant table: every safe variant that exists, in a fixed order (the CLI, the
// benchmarks and the property tests iterate it).
const std::vector<std::string>& variant_names();

// The strongest variant measured (the default of `hocbs solve` and `hocbs render`).
std::string default_variant();

}  // namespace hocbs
