// Space-time A* for one agent (Silver 2005; the CBS low level of Sharon et al. 2015).
#include "low_level/space_time_astar.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstdint>
#include <tuple>
#include <unordered_map>

#include "core/distance_table.hpp"

namespace hocbs {

namespace {

struct Node {
    Cell cell;
    int t;
    int f;
    int conflicts;
    int parent;
    bool waited_at_goal;
    bool closed = false;
    bool stale = false;
};

// State key -> node index, open addressing with generation stamps so that clearing
// between searches costs nothing (one per thread, reused by every search). A slot holds
// its key, value and stamp together: a probe touches one cache line.
class StateIndex {
  public:
    void clear() {
        // A table grown by one big search is cut back when the last search used a
        // small part of it: probes into a big table miss the cache.
        if (slots_.size() > (std::size_t{1} << 16) && 64 * size_ < slots_.size()) {
            slots_ = std::vector<Slot>(std::bit_ceil(std::max<std::size_t>(1024, 4 * size_)));
            generation_ = 0;
        }
        if (++generation_ == 0) {  // wrapped: wipe the stamps once
            for (Slot& slot : slots_) slot.stamp = 0;
            generation_ = 1;
        }
        size_ = 0;
    }
    // Polled while a big table is rehashed (tens of millions of states take longer than
    // a limit's slack); a limit reached there leaves the old table as it was.
    void set_budget(Budget* budget) { budget_ = budget; }
    // The slot of `key`: its value (node index) if present, else -1 and a slot to fill.
    int* find_or_slot(std::uint64_t key, bool& present) {
        if (2 * (size_ + 1) > slots_.size()) grow();
        const std::size_t mask = slots_.size() - 1;
        std::size_t i = hash(key) & mask;
        while (slots_[i].stamp == generation_) {
            if (slots_[i].key == key) {
                present = true;
                return &slots_[i].value;
            }
            i = (i + 1) & mask;
        }
        present = false;
        slots_[i] = {key, -1, generation_};
        ++size_;
        return &slots_[i].value;
    }

  private:
    struct Slot {
        std::uint64_t key = 0;
        int value = 0;
        std::uint32_t stamp = 0;
    };
    static std::size_t hash(std::uint64_t x) {
        x ^= x >> 33;
        x *= 0xFF51AFD7ED558CCDULL;
        x ^= x >> 33;
        return static_cast<std::size_t>(x);
    }
    void grow() {
        const std::size_t capacity = std::max<std::size_t>(1024, 2 * slots_.size());
        std::vector<Slot> slots(capacity);
        for (std::size_t i = 0; i < slots_.size(); ++i) {
            if (budget_ && (i & 0xFFFF) == 0) budget_->check();
            if (slots_[i].stamp != generation_) continue;
            std::size_t j = hash(slots_[i].key) & (capacity - 1);
            while (slots[j].stamp == 1) j = (j + 1) & (capacity - 1);
            slots[j] = {slots_[i].key, slots_[i].value, 1};
        }
        slots_.swap(slots);
        generation_ = 1;
    }
    std::vector<Slot> slots_;
    std::uint32_t generation_ = 1;
    std::size_t size_ = 0;
    Budget* budget_ = nullptr;
};

// The open list of find_path, smallest (packed order key, node index) first; the key's
// top bits are f. Node indices are unique, so this is a total order and the pops come
// out the same from any correct structure. Entries are kept in buckets by f: only the
// bucket of the smallest f is a heap (4-ary: shallower), the others are plain vectors
// made a heap when their turn comes. Most entries of a search are never popped (it ends
// at the optimal f), and those cost one append instead of a climb through a big heap.
class OpenList {
  public:
    struct Entry {
        std::uint64_t key;
        int id;
    };
    static constexpr int kKeyShift = 44;  // f = key >> kKeyShift
    void clear() {
        for (std::size_t b = lowest_; b < used_; ++b) buckets_[b].clear();
        lowest_ = current_ = used_ = size_ = 0;
    }
    bool empty() const { return size_ == 0; }
    void push(Entry e) {
        const auto b = static_cast<std::size_t>(e.key >> kKeyShift);  // f
        if (b >= buckets_.size()) buckets_.resize(b + 1);
        if (size_ == 0 && used_ == 0) lowest_ = current_ = b;  // the search's first entry
        lowest_ = std::min(lowest_, b);
        used_ = std::max(used_, b + 1);
        ++size_;
        std::vector<Entry>& bucket = buckets_[b];
        if (b > current_) {
            bucket.push_back(e);
        } else if (b == current_) {
            sift_up(bucket, e);
        } else {  // below the current f (not for a consistent heuristic): its turn now
            current_ = b;
            bucket.push_back(e);
            heapify(bucket);
        }
    }
    int pop() {
        while (buckets_[current_].empty()) {
            ++current_;
            heapify(buckets_[current_]);
        }
        --size_;
        return pop_from(buckets_[current_]);
    }

  private:
    static bool before(const Entry& a, const Entry& b) {
        return a.key != b.key ? a.key < b.key : a.id < b.id;
    }
    static void sift_up(std::vector<Entry>& heap, Entry e) {
        std::size_t i = heap.size();
        heap.push_back(e);
        while (i > 0) {
            const std::size_t parent = (i - 1) / 4;
            if (!before(e, heap[parent])) break;
            heap[i] = heap[parent];
            i = parent;
        }
        heap[i] = e;
    }
    static void sift_down(std::vector<Entry>& heap, std::size_t i, Entry e) {
        const std::size_t n = heap.size();
        for (;;) {
            const std::size_t first = 4 * i + 1;
            if (first >= n) break;
            std::size_t best = first;
            const std::size_t end = std::min(first + 4, n);
            for (std::size_t c = first + 1; c < end; ++c)
                if (before(heap[c], heap[best])) best = c;
            if (!before(heap[best], e)) break;
            heap[i] = heap[best];
            i = best;
        }
        heap[i] = e;
    }
    static void heapify(std::vector<Entry>& heap) {
        if (heap.size() < 2) return;
        for (std::size_t i = (heap.size() - 2) / 4 + 1; i-- > 0;) sift_down(heap, i, heap[i]);
    }
    static int pop_from(std::vector<Entry>& heap) {
        const int top = heap.front().id;
        const Entry last = heap.back();
        heap.pop_back();
        if (!heap.empty()) sift_down(heap, 0, last);
        return top;
    }
    std::vector<std::vector<Entry>> buckets_;  // by f; [lowest_, used_) used by this search
    std::size_t lowest_ = 0, current_ = 0, used_ = 0, size_ = 0;
};

}  // namespace

int earliest_arrival(const Grid& grid, Cell start, Cell target, Cell skip_from,
                     const ConstraintTable& ct, const std::vector<int>& dist,
                     long long max_expansions, int fallback) {
    if (!grid.is_free(start) || dist[start] >= DistanceTable::kUnreachable)
        return DistanceTable::kUnreachable;
    if (!ct.vertex_allowed(start, 0)) return DistanceTable::kUnreachable;
    if (start == target) return 0;
    // After `settle` the constraints no longer depend on time: states merge per cell,
    // keeping the earliest time reached. (A state is generated first at a later time
    // than its earliest whenever the heuristic is inexact, e.g. with a move skipped;
    // dropping the earlier one then returned an arrival too late, which is unsound for
    // the corridor ranges built on it: proofs/README.md, "earliest_arrival".)
    const int settle = ct.last_constrained_time() + 1;
    // Merged state -> earliest time seen, and the open list: scratch reused across
    // calls on this thread (the corridor reasoning asks this at many CT nodes).
    thread_local StateIndex best;
    best.clear();
    auto key = [&](Cell c, int t) {
        return static_cast<std::uint64_t>(c) * static_cast<std::uint64_t>(settle + 1) +
               static_cast<std::uint64_t>(std::min(t, settle));
    };
    // Smallest t + dist first, then the later t (deeper).
    using Item = std::tuple<int, int, Cell>;  // (f, -t, cell)
    thread_local std::vector<Item> open;
    open.clear();
    auto push = [&](const Item& item) {
        open.push_back(item);
        std::push_heap(open.begin(), open.end(), std::greater<>());
    };
    push({dist[start], 0, start});
    bool present = false;
    *best.find_or_slot(key(start, 0), present) = 0;
    long long expansions = 0;
    while (!open.empty()) {
        std::pop_heap(open.begin(), open.end(), std::greater<>());
        const Cell c = std::get<2>(open.back());
        const int now = -std::get<1>(open.back());
        open.pop_back();
        if (*best.find_or_slot(key(c, now), present) < now)
            continue;  // reached earlier since: stale
        // Popped in order of t + dist (a consistent heuristic), so the first time the
        // target comes out is the earliest arrival.
        if (c == target) return now;
        if (++expansions > max_expansions) return fallback;
        const int t = now + 1;
        auto step = [&](Cell next) {
            if (next == target && c == skip_from) return;
            if (!ct.move_allowed(c, next, t)) return;
            if (dist[next] >= DistanceTable::kUnreachable) return;
            bool seen = false;
            int* earliest = best.find_or_slot(key(next, t), seen);
            if (seen && *earliest <= t) return;
            *earliest = t;
            push({t + dist[next], -t, next});
        };
        step(c);
        for (Cell n : grid.neighbours(c)) step(n);
    }
    return DistanceTable::kUnreachable;
}

std::vector<std::pair<Cell, int>> earliest_blocks(const ConstraintTable& table) {
    std::vector<std::pair<Cell, int>> blocks = table.forever_blocked();
    std::sort(blocks.begin(), blocks.end());
    std::vector<std::pair<Cell, int>> out;
    for (const auto& b : blocks)
        if (out.empty() || out.back().first != b.first) out.push_back(b);
    return out;
}

std::vector<int> deadlines(const Grid& grid, Cell goal,
                           const std::vector<std::pair<Cell, int>>& blocks) {
    constexpr int kNone = kNoDeadline;
    const std::size_t n_cells = static_cast<std::size_t>(grid.num_cells());
    std::vector<int> until(n_cells, kNone);
    int latest = -1;  // the latest finite until[c] - 1
    for (const auto& [cell, from] : blocks) {
        until[cell] = std::min(until[cell], from);
        latest = std::max(latest, from - 1);
    }
    std::vector<int> deadline(n_cells, -1);
    if (!grid.is_free(goal)) return deadline;
    auto capped = [&](Cell n, int via) {
        return std::min(via, until[n] == kNone ? kNone : until[n] - 1);
    };
    // Largest deadline first (a max-min path problem), in two phases. First the cells
    // joined to the goal by unblocked cells: no deadline (a breadth-first search).
    std::vector<Cell> frontier;
    if (until[goal] == kNone) {
        deadline[goal] = kNone;
        frontier.push_back(goal);
        for (std::size_t i = 0; i < frontier.size(); ++i) {
            for (Cell n : grid.neighbours(frontier[i])) {
                if (until[n] == kNone && deadline[n] != kNone) {
                    deadline[n] = kNone;
                    frontier.push_back(n);
                }
            }
        }
    }
    // Then the finite deadlines, at most `latest`, from the largest down: one bucket per
    // value (a cell may be in several; only its current value counts).
    if (latest < 0) return deadline;
    // (Scratch reused across calls on this thread: emptied, its capacity kept.)
    thread_local std::vector<std::vector<Cell>> bucket;
    if (bucket.size() < static_cast<std::size_t>(latest) + 1)
        bucket.resize(static_cast<std::size_t>(latest) + 1);
    for (int v = 0; v <= latest; ++v) bucket[v].clear();
    auto offer = [&](Cell n, int cand) {
        if (cand > deadline[n]) {
            deadline[n] = cand;
            bucket[cand].push_back(n);
        }
    };
    if (until[goal] == kNone) {
        for (Cell c : frontier)
            for (Cell n : grid.neighbours(c))
                if (until[n] != kNone) offer(n, capped(n, kNone));
    } else {
        offer(goal, until[goal] - 1);
    }
    for (int v = latest; v >= 0; --v) {
        // (Offers from a cell of value v go to buckets below v: the loop below never
        // sees its own bucket grow.)
        for (std::size_t i = 0; i < bucket[v].size(); ++i) {
            const Cell c = bucket[v][i];
            if (deadline[c] != v) continue;  // raised since
            for (Cell n : grid.neighbours(c)) offer(n, capped(n, v - 1));
        }
    }
    return deadline;
}

std::optional<Path> find_path(const PathRequest& req, LowLevelStats& stats) {
    assert(req.grid && req.distance_to_goal && req.constraints);
    ++stats.calls;
    const Grid& grid = *req.grid;
    const std::vector<int>& dist = *req.distance_to_goal;
    const ConstraintTable& ct = *req.constraints;
    if (!grid.is_free(req.start) || dist[req.start] >= DistanceTable::kUnreachable) return {};
    const int earliest_finish = ct.earliest_finish();
    if (earliest_finish >= kForever) return {};
    if (!ct.vertex_allowed(req.start, 0)) return {};
    // Deadlines from the cells blocked for good (given, or computed here).
    std::vector<int> own_deadlines;
    const std::vector<int>* deadline = nullptr;
    if (!ct.forever_blocked().empty()) {
        if (req.deadlines) {
            deadline = req.deadlines;
        } else {
            own_deadlines = deadlines(grid, req.goal, earliest_blocks(ct));
            deadline = &own_deadlines;
        }
        if ((*deadline)[req.start] < 0) return {};
    }

    // After `settle`, neither the constraints nor the avoidance table depend on time.
    const int settle = std::max({ct.last_constrained_time(), req.avoid ? req.avoid->horizon() : 0,
                                 earliest_finish}) +
                       1;
    auto heuristic = [&](Cell c, int t) { return std::max(dist[c], earliest_finish - t); };
    // A state is (cell, time, waited-at-goal): whether the agent reached the goal cell
    // by waiting there. Only an arrival (or the start) can be the time after which the
    // agent stays at its goal, i.e. its cost (which length constraints bound).
    auto state_key = [&](Cell c, int t, bool waited) {
        return ((static_cast<std::uint64_t>(c) * static_cast<std::uint64_t>(settle + 1) +
                 static_cast<std::uint64_t>(std::min(t, settle)))
                << 1) |
               static_cast<std::uint64_t>(waited);
    };

    // Scratch reused across searches on this thread (no allocation once warm).
    thread_local std::vector<Node> nodes;
    // The open list, smallest (packed order key, node index) first. The key orders by
    // f, then fewer conflicts, then deeper (conflicts and depth saturate, which only
    // coarsens ties); equal keys go older first.
    thread_local OpenList heap;
    thread_local StateIndex seen;
    nodes.clear();
    heap.clear();
    seen.clear();
    seen.set_budget(req.budget);
    auto order_key = [](int f, int conflicts, int t) {
        constexpr std::uint64_t kConflictMax = (1U << 20) - 1, kDepthMax = (1U << 24) - 1;
        const std::uint64_t c =
            std::min<std::uint64_t>(static_cast<std::uint64_t>(conflicts), kConflictMax);
        const std::uint64_t d =
            kDepthMax - std::min<std::uint64_t>(static_cast<std::uint64_t>(t), kDepthMax);
        return (static_cast<std::uint64_t>(f) << OpenList::kKeyShift) | (c << 24) | d;
    };

    auto push = [&](Cell c, int t, int conflicts, int parent, bool waited) {
        // Above the bound the state is dropped before it takes a slot: a slot taken and
        // left without a node index would be found later with the value a former
        // search left there (the table is reused), and that node marked stale.
        const int f = std::max(t + heuristic(c, t), req.min_cost);
        if (f > req.max_cost) return;
        bool present = false;
        int* slot = seen.find_or_slot(state_key(c, t, waited), present);
        if (present) {
            // After `settle` a state stands for every time of its cell: an earlier arrival
            // replaces a later one even when that was expanded already. (With min_cost
            // many states tie at f = min_cost and go deeper first, so a later time can be
            // expanded before an earlier one; dropping the earlier one then answered a
            // cost too high, found by mapf-certify: 98 for 97 on maze-32-32-2.)
            assert(*slot >= 0 && *slot < static_cast<int>(nodes.size()));
            Node& old = nodes[*slot];
            if (old.closed ? old.t <= t : (old.t < t || (old.t == t && old.conflicts <= conflicts)))
                return;
            old.stale = true;
        }
        nodes.push_back({c, t, f, conflicts, parent, waited});
        const int id = static_cast<int>(nodes.size()) - 1;
        *slot = id;
        heap.push({order_key(f, conflicts, t), id});
        ++stats.generated;
    };

    push(req.start, 0, 0, -1, false);
    while (!heap.empty()) {
        const int id = heap.pop();
        if (nodes[id].stale) continue;
        if (req.budget) req.budget->poll();
        nodes[id].closed = true;
        const Node cur = nodes[id];
        ++stats.expanded;
        if (cur.cell == req.goal && !cur.waited_at_goal && ct.can_finish_at(cur.t)) {
            Path path(cur.t + 1);
            for (int n = id; n >= 0; n = nodes[n].parent) path[nodes[n].t] = nodes[n].cell;
            return path;
        }
        const int t = cur.t + 1;
        auto expand = [&](Cell next) {
            if (!ct.move_allowed(cur.cell, next, t)) return;
            if (deadline && t > (*deadline)[next]) return;
            if (t + heuristic(next, t) > ct.latest_finish() && ct.latest_finish() < kForever)
                return;
            int conflicts = cur.conflicts;
            if (req.avoid) {
                conflicts += req.avoid->vertex_conflicts(next, t) +
                             req.avoid->edge_conflicts(cur.cell, next, t);
            }
            push(next, t, conflicts, id, next == req.goal && cur.cell == req.goal);
        };
        expand(cur.cell);  // wait
        for (Cell n : grid.neighbours(cur.cell)) expand(n);
    }
    return {};
}

}  // namespace hocbs
