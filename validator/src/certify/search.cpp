// The checker's single-agent searches: A* over (cell, min(t, T + 1)) with a
// consistent heuristic, closing a state when it is popped and keeping the earliest
// time per merged state (a later push never hides an earlier one: the table keeps the
// best time and an earlier time replaces a later one). BFS distances and their cache.
#include "mapfv/certify/search.hpp"

#include <algorithm>

namespace mapfv::cert {

void WorkBudget::charge(std::uint64_t n) {
    used_ += n;
    piece_ += n;
    if (piece_ > per_piece_)
        throw WorkLimit(what_ + " needs more than " + std::to_string(per_piece_) +
                        " work units (the per-search limit)");
    if (used_ > total_)
        throw WorkLimit("the check needs more than " + std::to_string(total_) +
                        " work units in total (stopped at " + what_ + ")");
}

std::vector<int> bfs_distances(const Grid& grid, int source) {
    std::vector<int> dist(grid.size(), kUnreachable);
    const int w = grid.width(), h = grid.height();
    std::vector<int> queue;
    queue.reserve(grid.size());
    dist[static_cast<std::size_t>(source)] = 0;
    queue.push_back(source);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int c = queue[head];
        const int x = c % w, y = c / w;
        const int d = dist[static_cast<std::size_t>(c)] + 1;
        auto visit = [&](int nx, int ny) {
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) return;
            const int n = ny * w + nx;
            if (dist[static_cast<std::size_t>(n)] != kUnreachable || grid.blocked({nx, ny})) return;
            dist[static_cast<std::size_t>(n)] = d;
            queue.push_back(n);
        };
        visit(x + 1, y);
        visit(x - 1, y);
        visit(x, y + 1);
        visit(x, y - 1);
    }
    return dist;
}

std::shared_ptr<const std::vector<int>> DistanceCache::from(int source) {
    if (const auto it = index_.find(source); it != index_.end()) {
        entries_.splice(entries_.begin(), entries_, it->second);
        return entries_.front().second;
    }
    auto d = std::make_shared<const std::vector<int>>(bfs_distances(*grid_, source));
    ++computed_;
    entries_.emplace_front(source, d);
    index_[source] = entries_.begin();
    while (entries_.size() > std::max<std::size_t>(capacity_, 1)) {
        index_.erase(entries_.back().first);
        entries_.pop_back();
    }
    return d;
}

// ---- workspace -------------------------------------------------------------------

struct SearchWorkspace::Impl {
    struct Node {
        int cell;
        int parent;  // arena index, -1 for the start
        std::int64_t g;
        bool closed;
    };
    struct Entry {
        std::int64_t f, g;
        std::uint32_t node;
        bool terminal;
    };
    // Heap order: least f, then greatest g, then terminal first, then the older node.
    static bool after(const Entry& a, const Entry& b) noexcept {
        if (a.f != b.f) return a.f > b.f;
        if (a.g != b.g) return a.g < b.g;
        if (a.terminal != b.terminal) return !a.terminal;
        return a.node > b.node;
    }

    std::vector<std::uint64_t> keys;
    std::vector<std::uint32_t> values;
    std::vector<std::uint32_t> stamps;
    std::uint32_t stamp = 0;
    std::size_t count = 0;
    std::vector<Node> nodes;
    std::vector<Entry> heap;

    void reset() {
        if (keys.empty()) {
            keys.assign(1024, 0);
            values.assign(1024, 0);
            stamps.assign(1024, 0);
        }
        if (++stamp == 0) {  // wrapped: clear for real
            std::fill(stamps.begin(), stamps.end(), 0);
            stamp = 1;
        }
        count = 0;
        nodes.clear();
        heap.clear();
    }
    static std::size_t hash(std::uint64_t k) noexcept {
        k ^= k >> 33;
        k *= 0xff51afd7ed558ccdULL;
        k ^= k >> 33;
        return static_cast<std::size_t>(k);
    }
    // The arena index stored for key, or -1.
    std::int64_t get(std::uint64_t key) const noexcept {
        const std::size_t mask = keys.size() - 1;
        for (std::size_t s = hash(key) & mask;; s = (s + 1) & mask) {
            if (stamps[s] != stamp) return -1;
            if (keys[s] == key) return values[s];
        }
    }
    void put(std::uint64_t key, std::uint32_t value) {
        if ((count + 1) * 2 > keys.size()) grow();
        const std::size_t mask = keys.size() - 1;
        for (std::size_t s = hash(key) & mask;; s = (s + 1) & mask) {
            if (stamps[s] != stamp) {
                stamps[s] = stamp;
                keys[s] = key;
                values[s] = value;
                ++count;
                return;
            }
            if (keys[s] == key) {
                values[s] = value;
                return;
            }
        }
    }
    void grow() {
        std::vector<std::uint64_t> old_keys(keys.size() * 2, 0);
        std::vector<std::uint32_t> old_values(keys.size() * 2, 0), old_stamps(keys.size() * 2, 0);
        old_keys.swap(keys);
        old_values.swap(values);
        old_stamps.swap(stamps);
        const std::uint32_t old_stamp = stamp;
        stamp = 1;
        count = 0;
        for (std::size_t i = 0; i < old_keys.size(); ++i)
            if (old_stamps[i] == old_stamp) put(old_keys[i], old_values[i]);
    }
    void push(const Entry& e) {
        heap.push_back(e);
        std::push_heap(heap.begin(), heap.end(), after);
    }
    Entry pop() {
        std::pop_heap(heap.begin(), heap.end(), after);
        const Entry e = heap.back();
        heap.pop_back();
        return e;
    }
};

SearchWorkspace::SearchWorkspace() : impl_(std::make_unique<Impl>()) {}
SearchWorkspace::~SearchWorkspace() = default;

namespace {

// The wait and the four moves from `cell`, to passable cells.
struct Neighbours {
    int cells[5];
    int n = 0;
};
Neighbours successors(const Grid& grid, int cell) {
    Neighbours out;
    const int w = grid.width(), h = grid.height();
    const int x = cell % w, y = cell / w;
    out.cells[out.n++] = cell;
    if (x + 1 < w && !grid.blocked({x + 1, y})) out.cells[out.n++] = cell + 1;
    if (x > 0 && !grid.blocked({x - 1, y})) out.cells[out.n++] = cell - 1;
    if (y + 1 < h && !grid.blocked({x, y + 1})) out.cells[out.n++] = cell + w;
    if (y > 0 && !grid.blocked({x, y - 1})) out.cells[out.n++] = cell - w;
    return out;
}

// The merged state key of (cell, t): times after the last constrained time T share
// one key per cell (there the problem is static). Refuses (WorkLimit) a T so large
// that cells x (T + 2) would not fit the key: distinct states must never share one.
struct KeyOf {
    std::int64_t layers;  // T + 2
    KeyOf(const Grid& grid, std::int64_t last_time) : layers(last_time + 2) {
        if (last_time >= (std::int64_t{1} << 36) || grid.size() >= (std::size_t{1} << 27))
            throw WorkLimit("a search with constrained times up to " + std::to_string(last_time) +
                            " on a map of " + std::to_string(grid.size()) + " cells is too large");
    }
    std::uint64_t operator()(int cell, std::int64_t t) const noexcept {
        const std::int64_t tau = std::min(t, layers - 1);
        return static_cast<std::uint64_t>(cell) * static_cast<std::uint64_t>(layers) +
               static_cast<std::uint64_t>(tau);
    }
};

std::vector<int> path_to(const SearchWorkspace::Impl& ws, std::uint32_t node) {
    std::vector<int> path;
    for (std::int64_t i = node; i >= 0; i = ws.nodes[static_cast<std::size_t>(i)].parent)
        path.push_back(ws.nodes[static_cast<std::size_t>(i)].cell);
    std::reverse(path.begin(), path.end());
    return path;
}

}  // namespace

CostResult optimal_cost(const Grid& grid, const ConstraintTable& table, int start, int goal,
                        std::span<const int> to_goal, WorkBudget& budget,
                        SearchWorkspace& workspace) {
    CostResult result;
    if (to_goal[static_cast<std::size_t>(start)] == kUnreachable) return result;
    if (table.earliest_stay() == kInfinite || !table.allowed(start, 0)) return result;
    const std::int64_t c0 =
        std::max({table.earliest_stay(), table.length_min() + 1, std::int64_t{0}});
    const std::int64_t lmax = table.length_max();
    if (c0 > lmax) return result;
    if (start == goal && c0 == 0) {
        result.cost = 0;
        result.path = {start};
        return result;
    }
    SearchWorkspace::Impl& ws = workspace.impl();
    ws.reset();
    const KeyOf key(grid, table.last_time());
    using Entry = SearchWorkspace::Impl::Entry;
    ws.nodes.push_back({start, -1, 0, false});
    ws.put(key(start, 0), 0);
    ws.push({std::max<std::int64_t>(to_goal[static_cast<std::size_t>(start)], c0), 0, 0, false});
    while (!ws.heap.empty()) {
        const Entry e = ws.pop();
        if (e.terminal) {
            result.cost = e.g;
            result.path = path_to(ws, e.node);
            return result;
        }
        auto& node = ws.nodes[e.node];
        if (node.closed || ws.get(key(node.cell, node.g)) != e.node) continue;  // stale
        node.closed = true;
        budget.charge();
        ++result.expanded;
        const int x = node.cell;
        const std::int64_t t = node.g + 1;
        const Neighbours next = successors(grid, x);
        for (int i = 0; i < next.n; ++i) {
            const int y = next.cells[i];
            const int h = to_goal[static_cast<std::size_t>(y)];
            if (h == kUnreachable) continue;
            const std::int64_t f = std::max(t + h, c0);
            if (f > lmax) continue;
            if (!table.allowed(y, t) || !table.move_allowed(x, y, t)) continue;
            const auto parent = e.node;
            if (y == goal && x != goal && t >= c0) {
                // Arrives at the goal at t, from another cell, late enough to stay.
                ws.nodes.push_back({y, static_cast<int>(parent), t, true});
                ws.push({t, t, static_cast<std::uint32_t>(ws.nodes.size() - 1), true});
            }
            const std::uint64_t k = key(y, t);
            const std::int64_t old = ws.get(k);
            if (old >= 0) {
                const auto& o = ws.nodes[static_cast<std::size_t>(old)];
                if (o.closed || o.g <= t) continue;
            }
            ws.nodes.push_back({y, static_cast<int>(parent), t, false});
            const auto idx = static_cast<std::uint32_t>(ws.nodes.size() - 1);
            ws.put(k, idx);
            ws.push({f, t, idx, false});
        }
    }
    return result;
}

std::int64_t earliest_arrival(const Grid& grid, const ConstraintTable& table, int start, int goal,
                              int target, int skip_from, std::span<const int> to_target,
                              WorkBudget& budget, SearchWorkspace& workspace) {
    const std::int64_t lmax = table.length_max();
    auto allowed = [&](int cell, std::int64_t t) {
        return table.allowed(cell, t) && (t < lmax || cell == goal);
    };
    if (to_target[static_cast<std::size_t>(start)] == kUnreachable || !allowed(start, 0))
        return kInfinite;
    if (start == target) return 0;
    SearchWorkspace::Impl& ws = workspace.impl();
    ws.reset();
    const KeyOf key(grid, table.last_time());
    using Entry = SearchWorkspace::Impl::Entry;
    ws.nodes.push_back({start, -1, 0, false});
    ws.put(key(start, 0), 0);
    ws.push({to_target[static_cast<std::size_t>(start)], 0, 0, false});
    while (!ws.heap.empty()) {
        const Entry e = ws.pop();
        auto& node = ws.nodes[e.node];
        if (node.closed || ws.get(key(node.cell, node.g)) != e.node) continue;  // stale
        if (node.cell == target) return node.g;
        node.closed = true;
        budget.charge();
        const int x = node.cell;
        const std::int64_t t = node.g + 1;
        const Neighbours next = successors(grid, x);
        for (int i = 0; i < next.n; ++i) {
            const int y = next.cells[i];
            const int h = to_target[static_cast<std::size_t>(y)];
            if (h == kUnreachable) continue;
            if (y == target && x == skip_from) continue;
            if (!allowed(y, t) || !table.move_allowed(x, y, t)) continue;
            const std::uint64_t k = key(y, t);
            const std::int64_t old = ws.get(k);
            if (old >= 0) {
                const auto& o = ws.nodes[static_cast<std::size_t>(old)];
                if (o.closed || o.g <= t) continue;
            }
            ws.nodes.push_back({y, static_cast<int>(e.node), t, false});
            const auto idx = static_cast<std::uint32_t>(ws.nodes.size() - 1);
            ws.put(k, idx);
            ws.push({t + h, t, idx, false});
        }
    }
    return kInfinite;
}

}  // namespace mapfv::cert
