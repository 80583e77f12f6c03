// The certificate reader: JSON Lines into records, with every structural rule of
// docs/certificates.md ("File layout", "Constraints", "Split rules" bindings) checked
// as the lines come, so that a flaw is reported at its line.
#include "reader.hpp"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <unordered_map>

#include "mapfv/input_error.hpp"
#include "text.hpp"

namespace mapfv::cert {

using json = nlohmann::json;

std::string to_string(Rule rule) {
    switch (rule) {
        case Rule::cbs_vertex:
            return "cbs_vertex";
        case Rule::cbs_edge:
            return "cbs_edge";
        case Rule::semi_head_on_edge:
            return "semi_head_on_edge";
        case Rule::head_on_edge:
            return "head_on_edge";
        case Rule::semi_head_on_vertex:
            return "semi_head_on_vertex";
        case Rule::head_on_vertex:
            return "head_on_vertex";
        case Rule::target:
            return "target";
        case Rule::corridor:
            return "corridor";
        case Rule::pseudo_corridor:
            return "pseudo_corridor";
        case Rule::target_corridor:
            return "target_corridor";
        case Rule::rectangle:
            return "rectangle";
        case Rule::generalised_rectangle:
            return "generalised_rectangle";
    }
    return "?";
}

std::size_t num_children(Rule rule) {
    switch (rule) {
        case Rule::semi_head_on_vertex:
            return 3;
        case Rule::head_on_vertex:
            return 4;
        default:
            return 2;
    }
}

namespace {

constexpr Rule kRules[] = {Rule::cbs_vertex,
                           Rule::cbs_edge,
                           Rule::semi_head_on_edge,
                           Rule::head_on_edge,
                           Rule::semi_head_on_vertex,
                           Rule::head_on_vertex,
                           Rule::target,
                           Rule::corridor,
                           Rule::pseudo_corridor,
                           Rule::target_corridor,
                           Rule::rectangle,
                           Rule::generalised_rectangle};

}  // namespace

std::vector<std::string> known_rules() {
    std::vector<std::string> out;
    for (Rule r : kRules) out.push_back(to_string(r));
    return out;
}

namespace {

// Largest id, claim, bound or weight accepted (sums of them stay far from overflow).
constexpr std::int64_t kMaxValue = std::int64_t{1} << 52;
constexpr int kMaxDepth = 32;

// A piece of input text for a message: at most 40 characters, control bytes escaped.
std::string shown(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x20 || c == 0x7f || c == '"' || c == '\\') {
            constexpr std::string_view hex = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += static_cast<char>(c);
        }
    }
    if (s.size() > 40) out += "...";
    return out;
}

// Where a flaw is: a line, and the node and tree when known.
struct Where {
    std::size_t line = 0;
    std::optional<std::int64_t> node;
    std::optional<std::int64_t> tree;
    std::optional<Rule> rule;
};

[[noreturn]] void fail(const Where& w, const std::string& message) {
    Flaw f;
    f.line = w.line;
    f.node = w.node;
    f.tree = w.tree;
    if (w.rule) f.rule = to_string(*w.rule);
    if (w.node) {
        f.message = "node " + std::to_string(*w.node) + " (";
        if (w.tree) f.message += "tree " + std::to_string(*w.tree) + ", ";
        f.message += "line " + std::to_string(w.line);
        if (w.rule) f.message += ", rule " + to_string(*w.rule);
        f.message += "): " + message;
    } else if (w.line > 0) {
        f.message = "line " + std::to_string(w.line) + ": " + message;
    } else {
        f.message = message;
    }
    throw Rejection(std::move(f));
}

// What a JSON value is, for messages (never the whole value: it may be huge).
std::string kind_of(const json& v) {
    switch (v.type()) {
        case json::value_t::null:
            return "null";
        case json::value_t::boolean:
            return v.get<bool>() ? "true" : "false";
        case json::value_t::number_integer:
            return std::to_string(v.get<std::int64_t>());
        case json::value_t::number_unsigned:
            return std::to_string(v.get<std::uint64_t>());
        case json::value_t::number_float:
            return "a fraction (or a number too large for a whole one)";
        case json::value_t::string:
            return "the string \"" + shown(v.get_ref<const std::string&>()) + "\"";
        case json::value_t::array:
            return "a list";
        case json::value_t::object:
            return "an object";
        default:
            return "an unsupported value";
    }
}

std::int64_t integer(const json& v, const Where& w, const std::string& what, std::int64_t lo,
                     std::int64_t hi) {
    std::optional<std::int64_t> x;
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        if (u <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
            x = static_cast<std::int64_t>(u);
    } else if (v.is_number_integer()) {
        x = v.get<std::int64_t>();
    }
    if (!x && !v.is_number()) fail(w, what + " must be a whole number, not " + kind_of(v));
    if (!x || *x < lo || *x > hi) {
        std::string got = x ? std::to_string(*x) : kind_of(v);
        if (x && *x > hi && hi > 0) fail(w, what + " is " + got + ", above " + std::to_string(hi));
        fail(w, what + " must be a whole number from " + std::to_string(lo) + " to " +
                    std::to_string(hi) + ", not " + got);
    }
    return *x;
}

// A time of a constraint or binding: a whole number in [lo, max_time]; a larger one
// is refused with the limit named.
std::int64_t time_value(const json& v, const Where& w, const std::string& what,
                        const CertifyOptions& o, std::int64_t lo = 0) {
    if (v.is_number_integer() || v.is_number_unsigned()) {
        const bool big = v.is_number_unsigned()
                             ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(o.max_time)
                             : v.get<std::int64_t>() > o.max_time;
        if (big)
            fail(w, "refused: " + what + " " + kind_of(v) +
                        " is above the largest time the checker accepts, " +
                        std::to_string(o.max_time) + " (the max_time option)");
        const std::int64_t t = v.get<std::int64_t>();
        if (t < lo)
            fail(w, what + " " + std::to_string(t) + " is negative" +
                        (lo == -1 ? " (below -1, the end of an empty range)" : ""));
        return t;
    }
    fail(w, what + " must be a whole number, not " + kind_of(v));
}

const json& member(const json& obj, const char* key, const Where& w, const std::string& what) {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(w, what + " lacks \"" + key + "\"");
    return *it;
}

void only_keys(const json& obj, std::initializer_list<const char*> allowed, const Where& w,
               const std::string& what) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool known = false;
        for (const char* k : allowed) known = known || it.key() == k;
        if (!known) fail(w, what + " has an unknown key \"" + shown(it.key()) + "\"");
    }
}

const json& object_of(const json& v, const Where& w, const std::string& what) {
    if (!v.is_object()) fail(w, what + " must be an object, not " + kind_of(v));
    return v;
}

const json& list_of(const json& v, const Where& w, const std::string& what) {
    if (!v.is_array()) fail(w, what + " must be a list, not " + kind_of(v));
    return v;
}

const std::string& string_of(const json& v, const Where& w, const std::string& what) {
    if (!v.is_string()) fail(w, what + " must be a string, not " + kind_of(v));
    return v.get_ref<const std::string&>();
}

// [x, y] with whole coordinates that fit an int (not yet checked against the map).
Cell cell_of(const json& v, const Where& w, const std::string& what) {
    if (!v.is_array() || v.size() != 2) fail(w, what + " must be a cell [x, y], not " + kind_of(v));
    const auto x = integer(v[0], w, what + "'s x", -(std::int64_t{1} << 30), std::int64_t{1} << 30);
    const auto y = integer(v[1], w, what + "'s y", -(std::int64_t{1} << 30), std::int64_t{1} << 30);
    return {static_cast<int>(x), static_cast<int>(y)};
}

Cell on_map(const json& v, const Where& w, const std::string& what, const Grid& g) {
    const Cell c = cell_of(v, w, what);
    if (!g.in_bounds(c))
        fail(w, what + " " + cell_text(c) + " is off the " + std::to_string(g.width()) + "x" +
                    std::to_string(g.height()) + " map");
    return c;
}

Cell free_cell(const json& v, const Where& w, const std::string& what, const Grid& g) {
    const Cell c = on_map(v, w, what, g);
    if (g.blocked(c))
        fail(w,
             what + " " + cell_text(c) + " is an obstacle ('" + std::string(1, g.symbol(c)) + "')");
    return c;
}

// ---- lines and JSON --------------------------------------------------------------

struct CertLine {
    std::string_view text;
    std::size_t number;
};

std::vector<CertLine> split_lines(std::string_view text, const std::string& file) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        throw InputError(file, 1,
                         "starts with a byte order mark (certificates are UTF-8 without one)");
    std::vector<CertLine> lines;
    std::size_t begin = 0, number = 1;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r')
            throw InputError(file, number, "a CR line end (certificates use LF line ends)");
        if (line.find_first_not_of(" \t") == std::string_view::npos)
            throw InputError(file, number, "an empty line (every line is one JSON value)");
        lines.push_back({line, number});
        begin = end + 1;
        ++number;
    }
    return lines;
}

struct DuplicateKey {
    std::string key;
};
struct TooDeep {};

json parse_line(const CertLine& line, const std::string& file) {
    std::vector<std::set<std::string>> keys;
    auto callback = [&](int depth, json::parse_event_t event, json& parsed) -> bool {
        if (depth > kMaxDepth) throw TooDeep{};
        switch (event) {
            case json::parse_event_t::object_start:
                keys.emplace_back();
                break;
            case json::parse_event_t::object_end:
                if (!keys.empty()) keys.pop_back();
                break;
            case json::parse_event_t::key:
                if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
                    throw DuplicateKey{parsed.get<std::string>()};
                break;
            default:
                break;
        }
        return true;
    };
    try {
        return json::parse(line.text.begin(), line.text.end(), callback);
    } catch (const json::exception& e) {  // parse errors, and number overflow (out_of_range 406)
        std::string m = e.what();
        if (const auto p = m.find("] "); p != std::string::npos) m = m.substr(p + 2);
        if (m.rfind("parse error at line 1, ", 0) == 0)
            m = m.substr(std::string("parse error at line 1, ").size());
        throw InputError(file, line.number, "not JSON: " + m);
    } catch (const DuplicateKey& d) {
        fail({line.number, {}, {}, {}},
             "the key \"" + shown(d.key) + "\" appears twice in one object");
    } catch (const TooDeep&) {
        fail({line.number, {}, {}, {}},
             "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
}

bool is_hex_digest(const std::string& s) {
    return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
               return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
           });
}

// ---- the records -------------------------------------------------------------------

class Reader {
  public:
    Reader(const std::string& file, Header header, const Instance& instance,
           const CertifyOptions& options)
        : file_(file), inst_(instance), opt_(options) {
        cert_.header = std::move(header);
    }

    Certificate read(const std::vector<CertLine>& lines) {
        bool ended = false;
        for (std::size_t i = 1; i < lines.size(); ++i) {
            const CertLine& line = lines[i];
            const Where w{line.number, {}, {}, {}};
            if (ended) fail(w, "a record after the end record");
            const json record = parse_line(line, file_);
            if (!record.is_object()) fail(w, "a record must be an object, not " + kind_of(record));
            const bool is_tree = record.contains("tree") && !record.contains("node");
            if (record.contains("node")) {
                read_node(record, w);
            } else if (is_tree) {
                read_tree(record, w);
            } else if (record.contains("end")) {
                read_end(record, w);
                ended = true;
            } else {
                fail(w,
                     "a record of an unknown kind (expected a \"tree\", \"node\" or \"end\" key)");
            }
        }
        const std::size_t last_line = lines.empty() ? 0 : lines.back().number;
        if (!ended)
            fail({last_line, {}, {}, {}}, "truncated: the certificate has no end record (after " +
                                              std::to_string(cert_.records) + " records)");
        finish(last_line);
        return std::move(cert_);
    }

  private:
    const TreeRecord* tree_by_id(std::int64_t id) const {
        const auto it = cert_.tree_index.find(id);
        return it == cert_.tree_index.end() ? nullptr
                                            : &cert_.trees[static_cast<std::size_t>(it->second)];
    }

    void read_tree(const json& r, const Where& w0) {
        only_keys(r, {"tree", "agents", "claim"}, w0, "the tree record");
        TreeRecord t;
        t.line = w0.line;
        t.id = integer(member(r, "tree", w0, "the tree record"), w0, "the tree id", 0, kMaxValue);
        const Where w{w0.line, {}, t.id, {}};
        if (tree_by_id(t.id)) fail(w, "tree " + std::to_string(t.id) + " is defined twice");
        const json& agents = list_of(member(r, "agents", w, "the tree record"), w, "\"agents\"");
        const auto k = static_cast<std::int64_t>(inst_.num_agents());
        for (const json& a : agents) {
            const auto v = integer(a, w, "an agent of tree " + std::to_string(t.id), 0, k - 1);
            if (!t.agents.empty() && v <= t.agents.back())
                fail(w, "the agents of tree " + std::to_string(t.id) +
                            " must be distinct and ascending");
            t.agents.push_back(static_cast<int>(v));
        }
        if (t.id == 0) {
            if (t.agents.size() != inst_.num_agents())
                fail(w, "tree 0 (the main tree) must have all " + std::to_string(k) +
                            " agents, not " + std::to_string(t.agents.size()));
        } else if (t.agents.size() != 2) {
            fail(w, "tree " + std::to_string(t.id) +
                        " must have two agents (every tree but 0 is a pair problem), not " +
                        std::to_string(t.agents.size()));
        }
        t.claim =
            integer(member(r, "claim", w, "the tree record"), w, "the tree's claim", 0, kMaxValue);
        if (t.id == 0 && t.claim != cert_.header.claim)
            fail(w, "tree 0 claims " + std::to_string(t.claim) + " but the header claims " +
                        std::to_string(cert_.header.claim));
        cert_.tree_index[t.id] = static_cast<int>(cert_.trees.size());
        cert_.trees.push_back(std::move(t));
        ++cert_.records;
    }

    bool in_tree(const TreeRecord& t, std::int64_t a) const {
        return std::binary_search(t.agents.begin(), t.agents.end(), static_cast<int>(a));
    }

    int agent_of(const json& v, const Where& w, const std::string& what,
                 const TreeRecord& t) const {
        const auto a = integer(v, w, what, 0, kMaxValue);
        if (!in_tree(t, a))
            fail(w, what + " " + std::to_string(a) + " is not an agent of tree " +
                        std::to_string(t.id));
        return static_cast<int>(a);
    }

    Constraint read_constraint(const json& v, const Where& w, const TreeRecord& t,
                               const std::string& what) const {
        if (!v.is_array() || v.empty() || !v[0].is_string())
            fail(w, what + " must be a list starting with its kind, not " + kind_of(v));
        const std::string& kind = v[0].get_ref<const std::string&>();
        const Grid& g = inst_.grid;
        auto arity = [&](std::size_t n) {
            if (v.size() != n)
                fail(w, what + " (\"" + kind + "\") must have " + std::to_string(n) +
                            " elements, not " + std::to_string(v.size()));
        };
        auto agent = [&] { return agent_of(v[1], w, what + "'s agent", t); };
        const std::string q = what + " (\"" + kind + "\")";
        if (kind == "vertex") {
            arity(4);
            return vertex(agent(), free_cell(v[2], w, q + "'s cell", g),
                          time_value(v[3], w, q + "'s time", opt_));
        }
        if (kind == "edge") {
            arity(5);
            const int a = agent();
            const Cell from = free_cell(v[2], w, q + "'s first cell", g);
            const Cell to = free_cell(v[3], w, q + "'s second cell", g);
            return edge(a, from, to, time_value(v[4], w, q + "'s time", opt_));
        }
        if (kind == "range") {
            arity(5);
            const int a = agent();
            const Cell c = free_cell(v[2], w, q + "'s cell", g);
            const std::int64_t t1 = time_value(v[3], w, q + "'s start", opt_);
            const std::int64_t t2 =
                v[4].is_null() ? kForever : time_value(v[4], w, q + "'s end", opt_, -1);
            return range(a, c, t1, t2);
        }
        if (kind == "barrier") {
            arity(5);
            const int a = agent();
            const Cell u = on_map(v[2], w, q + "'s first cell", g);
            const Cell e = on_map(v[3], w, q + "'s second cell", g);
            if (u.x != e.x && u.y != e.y)
                fail(w, q + ": " + cell_text(u) + " and " + cell_text(e) +
                            " are not on one row or column");
            return barrier(a, u, e, time_value(v[4], w, q + "'s time", opt_));
        }
        if (kind == "length_max" || kind == "length_min") {
            arity(3);
            const int a = agent();
            const std::int64_t tt = time_value(v[2], w, q + "'s time", opt_);
            return kind == "length_max" ? length_max(a, tt) : length_min(a, tt);
        }
        fail(w, what + " has an unknown kind \"" + shown(kind) +
                    "\" (known: vertex, edge, range, barrier, length_max, length_min)");
    }

    Binding read_binding(const json& b, Rule rule, const Where& w, const TreeRecord& t) const {
        object_of(b, w, "the binding");
        Binding out;
        const Grid& g = inst_.grid;
        auto two_agents = [&](const char* k1, const char* k2) {
            out.agent1 =
                agent_of(member(b, k1, w, "the binding"), w, std::string("\"") + k1 + "\"", t);
            out.agent2 =
                agent_of(member(b, k2, w, "the binding"), w, std::string("\"") + k2 + "\"", t);
            if (out.agent1 == out.agent2)
                fail(w, std::string("\"") + k1 + "\" and \"" + k2 + "\" are the same agent " +
                            std::to_string(out.agent1));
        };
        auto cell = [&](const char* k) {
            return free_cell(member(b, k, w, "the binding"), w, std::string("\"") + k + "\"", g);
        };
        auto time = [&](const char* k) {
            return time_value(member(b, k, w, "the binding"), w, std::string("\"") + k + "\"",
                              opt_);
        };
        auto chain = [&] {
            const json& c = list_of(member(b, "chain", w, "the binding"), w, "\"chain\"");
            if (c.size() > g.size() + 1) fail(w, "\"chain\" is longer than the map has cells");
            for (std::size_t i = 0; i < c.size(); ++i)
                out.chain.push_back(free_cell(c[i], w, "chain cell " + std::to_string(i), g));
        };
        switch (rule) {
            case Rule::cbs_vertex:
                only_keys(b, {"ai", "aj", "v", "t"}, w, "the binding");
                two_agents("ai", "aj");
                out.v = cell("v");
                out.t = time("t");
                break;
            case Rule::cbs_edge:
            case Rule::semi_head_on_edge:
            case Rule::head_on_edge:
                only_keys(b, {"ai", "aj", "u", "v", "t"}, w, "the binding");
                two_agents("ai", "aj");
                out.u = cell("u");
                out.v = cell("v");
                out.t = time("t");
                break;
            case Rule::semi_head_on_vertex:
            case Rule::head_on_vertex:
                only_keys(b, {"ai", "aj", "v", "t", "v_pre", "v_post"}, w, "the binding");
                two_agents("ai", "aj");
                out.v = cell("v");
                out.t = time("t");
                out.v_pre = cell("v_pre");
                if (rule == Rule::head_on_vertex || b.contains("v_post")) {
                    out.v_post = cell("v_post");
                    out.has_v_post = true;
                }
                break;
            case Rule::target:
                only_keys(b, {"ai", "aj", "t"}, w, "the binding");
                two_agents("ai", "aj");
                out.t = time("t");
                break;
            case Rule::corridor:
            case Rule::pseudo_corridor:
                only_keys(b, {"a1", "a2", "chain"}, w, "the binding");
                two_agents("a1", "a2");
                chain();
                break;
            case Rule::target_corridor:
                only_keys(b, {"ap", "ah", "chain", "j"}, w, "the binding");
                two_agents("ap", "ah");
                chain();
                out.j = integer(member(b, "j", w, "the binding"), w, "\"j\"", 0, kMaxValue);
                break;
            case Rule::generalised_rectangle: {
                only_keys(b, {"a1", "a2", "area"}, w, "the binding");
                two_agents("a1", "a2");
                const json& a = list_of(member(b, "area", w, "the binding"), w, "\"area\"");
                if (a.empty()) fail(w, "\"area\" has no cells");
                if (a.size() > g.size()) fail(w, "\"area\" has more cells than the map");
                for (std::size_t i = 0; i < a.size(); ++i)
                    out.area.push_back(free_cell(a[i], w, "area cell " + std::to_string(i), g));
                break;
            }
            case Rule::rectangle: {
                only_keys(b, {"h", "w", "sx", "sy", "c", "x0", "x1", "y0", "y1"}, w, "the binding");
                two_agents("h", "w");
                constexpr std::int64_t lim = std::int64_t{1} << 31;
                auto num = [&](const char* k) {
                    return integer(member(b, k, w, "the binding"), w, std::string("\"") + k + "\"",
                                   -lim, lim);
                };
                out.sx = num("sx");
                out.sy = num("sy");
                if ((out.sx != 1 && out.sx != -1) || (out.sy != 1 && out.sy != -1))
                    fail(w, "\"sx\" and \"sy\" must be 1 or -1");
                out.c = num("c");
                out.x0 = num("x0");
                out.x1 = num("x1");
                out.y0 = num("y0");
                out.y1 = num("y1");
                break;
            }
        }
        return out;
    }

    HeuristicEdge read_edge(const json& e, const Where& w, const TreeRecord& t,
                            std::size_t tree_index) {
        if (!e.is_array() || e.size() != 4)
            fail(w, "an \"h\" edge must be [i, j, w, why], not " + kind_of(e));
        HeuristicEdge out;
        out.i = agent_of(e[0], w, "an \"h\" edge's i", t);
        out.j = agent_of(e[1], w, "an \"h\" edge's j", t);
        if (out.i >= out.j)
            fail(w, "an \"h\" edge needs i < j, not " + std::to_string(out.i) + ", " +
                        std::to_string(out.j));
        out.w = integer(e[2], w,
                        "the weight of \"h\" edge (" + std::to_string(out.i) + ", " +
                            std::to_string(out.j) + ")",
                        1, kMaxValue);
        const json& why = object_of(e[3], w, "an \"h\" edge's why");
        only_keys(why, {"dependent", "tree"}, w, "an \"h\" edge's why");
        if (why.empty())
            fail(w, "an \"h\" edge's why names no justification (\"dependent\" or \"tree\")");
        if (why.contains("dependent")) {
            if (!why["dependent"].is_boolean() || !why["dependent"].get<bool>())
                fail(w, "\"dependent\" must be true, not " + kind_of(why["dependent"]));
            out.dependent = true;
        }
        if (why.contains("tree")) {
            const auto id = integer(why["tree"], w, "an \"h\" edge's tree", 0, kMaxValue);
            const auto it = cert_.tree_index.find(id);
            if (it == cert_.tree_index.end())
                fail(w, "an \"h\" edge refers to tree " + std::to_string(id) +
                            ", which is not defined before it");
            const TreeRecord& other = cert_.trees[static_cast<std::size_t>(it->second)];
            if (static_cast<std::size_t>(it->second) == tree_index)
                fail(w, "an \"h\" edge refers to its own tree " + std::to_string(id));
            if (other.agents != std::vector<int>{out.i, out.j})
                fail(w, "an \"h\" edge of agents " + std::to_string(out.i) + " and " +
                            std::to_string(out.j) + " refers to tree " + std::to_string(id) +
                            ", whose agents are not exactly these two");
            out.tree = it->second;
            auto& uses = cert_.trees[tree_index].uses;
            if (std::find(uses.begin(), uses.end(), out.tree) == uses.end())
                uses.push_back(out.tree);
        }
        return out;
    }

    std::optional<Rule> rule_named(const std::string& name) const {
        for (Rule r : kRules)
            if (to_string(r) == name) return r;
        return std::nullopt;
    }

    void read_node(const json& r, const Where& w0) {
        only_keys(r, {"node", "tree", "parent", "add", "bound", "h", "split"}, w0,
                  "the node record");
        NodeRecord n;
        n.line = w0.line;
        n.id = integer(member(r, "node", w0, "the node record"), w0, "the node id", 0, kMaxValue);
        Where w{w0.line, n.id, {}, {}};
        if (node_index_.count(n.id)) fail(w, "node id " + std::to_string(n.id) + " is used twice");
        const auto tree_id =
            integer(member(r, "tree", w, "the node record"), w, "the node's tree", 0, kMaxValue);
        const auto ti = cert_.tree_index.find(tree_id);
        if (ti == cert_.tree_index.end())
            fail(w, "tree " + std::to_string(tree_id) + " is not defined before this node");
        n.tree = ti->second;
        w.tree = tree_id;
        TreeRecord& tree = cert_.trees[static_cast<std::size_t>(n.tree)];
        const json& parent = member(r, "parent", w, "the node record");
        const auto pending = pending_.find(n.id);
        if (parent.is_null()) {
            if (tree.root >= 0)
                fail(w,
                     "a second root of tree " + std::to_string(tree_id) + " (the first is node " +
                         std::to_string(cert_.nodes[static_cast<std::size_t>(tree.root)].id) + ")");
            if (pending != pending_.end())
                fail(w,
                     "has no parent but node " +
                         std::to_string(cert_.nodes[static_cast<std::size_t>(pending->second)].id) +
                         "'s split names it as a child");
        } else {
            const auto pid = integer(parent, w, "the node's parent", 0, kMaxValue);
            const auto pi = node_index_.find(pid);
            if (pi == node_index_.end())
                fail(w, "its parent " + std::to_string(pid) + " is not a node given before it");
            const NodeRecord& p = cert_.nodes[static_cast<std::size_t>(pi->second)];
            if (p.tree != n.tree)
                fail(w, "its parent " + std::to_string(pid) + " is in another tree (" +
                            std::to_string(cert_.trees[static_cast<std::size_t>(p.tree)].id) + ")");
            if (!p.split)
                fail(w, "its parent " + std::to_string(pid) +
                            " has no split (a frontier node has no children)");
            if (pending == pending_.end() || pending->second != pi->second)
                fail(w,
                     "its parent " + std::to_string(pid) + "'s split does not name it as a child");
            n.parent = pi->second;
        }
        if (pending != pending_.end()) pending_.erase(pending);
        const json& add = list_of(member(r, "add", w, "the node record"), w, "\"add\"");
        for (std::size_t i = 0; i < add.size(); ++i)
            n.add.push_back(read_constraint(add[i], w, tree,
                                            "constraint " + std::to_string(i) + " of \"add\""));
        if (tree.id == 0 && n.parent < 0 && !n.add.empty())
            fail(w, "the root of tree 0 (the main tree) must add no constraints, it adds " +
                        std::to_string(n.add.size()));
        if (const auto b = r.find("bound"); b != r.end())
            n.bound = integer(*b, w, "the node's bound", 0, kMaxValue);
        if (const auto h = r.find("h"); h != r.end()) {
            for (const json& e : list_of(*h, w, "\"h\""))
                n.h.push_back(read_edge(e, w, tree, static_cast<std::size_t>(n.tree)));
        }
        if (const auto s = r.find("split"); s != r.end()) {
            object_of(*s, w, "the split");
            only_keys(*s, {"rule", "binding", "children"}, w, "the split");
            const std::string& name = string_of(member(*s, "rule", w, "the split"), w, "the rule");
            const auto rule = rule_named(name);
            if (!rule) {
                std::string why = name.rfind("unsafe_", 0) == 0
                                      ? " (an unsafe reproduction: its splits lose solutions)"
                                  : name.find("rect") != std::string::npos
                                      ? " (only the on-schedule \"rectangle\" is proved; a guarded "
                                        "or late-entrance rectangle is not)"
                                      : "";
                fail(w, "unknown rule \"" + shown(name) + "\"" + why);
            }
            w.rule = *rule;
            Split split;
            split.rule = *rule;
            split.binding = read_binding(member(*s, "binding", w, "the split"), *rule, w, tree);
            const json& children =
                list_of(member(*s, "children", w, "the split"), w, "\"children\"");
            if (children.size() != num_children(*rule))
                fail(w, "a " + to_string(*rule) + " split has " +
                            std::to_string(num_children(*rule)) + " children, this one names " +
                            std::to_string(children.size()));
            for (const json& c : children) {
                const auto cid = integer(c, w, "a child id", 0, kMaxValue);
                if (cid == n.id) fail(w, "the split names the node itself as a child");
                if (node_index_.count(cid))
                    fail(w, "child " + std::to_string(cid) + " is a node given before its parent");
                if (std::find(split.child_ids.begin(), split.child_ids.end(), cid) !=
                    split.child_ids.end())
                    fail(w, "the split names child " + std::to_string(cid) + " twice");
                if (pending_.count(cid))
                    fail(w, "child " + std::to_string(cid) + " is already named by node " +
                                std::to_string(
                                    cert_.nodes[static_cast<std::size_t>(pending_[cid])].id) +
                                "'s split");
                split.child_ids.push_back(cid);
            }
            for (std::int64_t cid : split.child_ids)
                pending_[cid] = static_cast<int>(cert_.nodes.size());
            n.split = std::move(split);
        }
        node_index_[n.id] = static_cast<int>(cert_.nodes.size());
        if (n.parent < 0) tree.root = static_cast<int>(cert_.nodes.size());
        cert_.nodes.push_back(std::move(n));
        ++cert_.records;
    }

    void read_end(const json& r, const Where& w) {
        only_keys(r, {"end"}, w, "the end record");
        const json& e = object_of(r["end"], w, "\"end\"");
        only_keys(e, {"records"}, w, "\"end\"");
        const auto n =
            integer(member(e, "records", w, "\"end\""), w, "the end record's count", 0, kMaxValue);
        if (static_cast<std::uint64_t>(n) != cert_.records)
            fail(w, "truncated or padded: the end record counts " + std::to_string(n) +
                        " records, the file has " + std::to_string(cert_.records) + " before it");
    }

    void finish(std::size_t last_line) {
        const Where w{last_line, {}, {}, {}};
        if (!tree_by_id(0)) fail(w, "the certificate has no tree 0 (the main tree)");
        for (const TreeRecord& t : cert_.trees)
            if (t.root < 0)
                fail({t.line, {}, t.id, {}}, "tree " + std::to_string(t.id) + " has no root node");
        if (!pending_.empty()) {
            // The first missing child in file order of its parent.
            std::pair<int, std::int64_t> first{std::numeric_limits<int>::max(), 0};
            for (const auto& [cid, p] : pending_) first = std::min(first, std::make_pair(p, cid));
            const NodeRecord& p = cert_.nodes[static_cast<std::size_t>(first.first)];
            fail({p.line, p.id, cert_.trees[static_cast<std::size_t>(p.tree)].id, p.split->rule},
                 "its split names child " + std::to_string(first.second) +
                     ", which is not in the file");
        }
        for (NodeRecord& n : cert_.nodes)
            if (n.split)
                for (std::int64_t cid : n.split->child_ids)
                    n.split->children.push_back(node_index_.at(cid));
        // Tree references must not form a cycle (a tree's bound would justify itself).
        std::vector<int> state(cert_.trees.size(), 0);  // 0 new, 1 on the path, 2 done
        for (std::size_t t = 0; t < cert_.trees.size(); ++t)
            check_acyclic(static_cast<int>(t), state);
    }

    void check_acyclic(int t, std::vector<int>& state) const {
        // Iterative DFS over the "uses" relation.
        if (state[static_cast<std::size_t>(t)] == 2) return;
        std::vector<std::pair<int, std::size_t>> stack{{t, 0}};
        state[static_cast<std::size_t>(t)] = 1;
        while (!stack.empty()) {
            auto& [cur, next] = stack.back();
            const auto& uses = cert_.trees[static_cast<std::size_t>(cur)].uses;
            if (next == uses.size()) {
                state[static_cast<std::size_t>(cur)] = 2;
                stack.pop_back();
                continue;
            }
            const int u = uses[next++];
            if (state[static_cast<std::size_t>(u)] == 1) {
                const TreeRecord& a = cert_.trees[static_cast<std::size_t>(cur)];
                const TreeRecord& b = cert_.trees[static_cast<std::size_t>(u)];
                fail({a.line, {}, a.id, {}}, "trees " + std::to_string(a.id) + " and " +
                                                 std::to_string(b.id) +
                                                 " justify heuristics with each other's bounds (a "
                                                 "cycle of tree references)");
            }
            if (state[static_cast<std::size_t>(u)] == 0) {
                state[static_cast<std::size_t>(u)] = 1;
                stack.push_back({u, 0});
            }
        }
    }

    const std::string& file_;
    const Instance& inst_;
    const CertifyOptions& opt_;
    Certificate cert_;
    std::unordered_map<std::int64_t, int> node_index_;
    std::unordered_map<std::int64_t, int> pending_;  // child id -> index of the node naming it
};

}  // namespace

void reject(std::size_t line, std::string message) { fail({line, {}, {}, {}}, message); }

void reject_node(const NodeRecord& node, const Certificate& cert, std::string message,
                 std::optional<Rule> rule) {
    fail({node.line, node.id, cert.trees[static_cast<std::size_t>(node.tree)].id, rule}, message);
}

Header read_header(std::string_view text, const std::string& file) {
    const std::vector<CertLine> lines =
        split_lines(text.substr(0, text.find('\n') == std::string_view::npos ? text.size()
                                                                             : text.find('\n') + 1),
                    file);
    if (lines.empty()) reject(0, "the certificate is empty (no header)");
    const CertLine& line = lines.front();
    const Where w{line.number, {}, {}, {}};
    const json h = parse_line(line, file);
    if (!h.is_object() || !h.contains("format"))
        fail(w, "not a hocbs certificate (line 1 must be the header object with \"format\")");
    only_keys(h, {"format", "version", "solver", "instance", "claim"}, w, "the header");
    const std::string& format = string_of(h["format"], w, "\"format\"");
    if (format != "hocbs-certificate")
        fail(w, "unknown format \"" + shown(format) + "\" (expected \"hocbs-certificate\")");
    const json& version = member(h, "version", w, "the header");
    if (!(version.is_number_integer() || version.is_number_unsigned()) ||
        version.get<std::int64_t>() != 1)
        fail(w,
             "unknown certificate version " + kind_of(version) + " (this checker reads version 1)");
    Header out;
    if (h.contains("solver")) out.solver = string_of(h["solver"], w, "\"solver\"");
    const json& inst = object_of(member(h, "instance", w, "the header"), w, "\"instance\"");
    only_keys(inst, {"map", "scen", "k", "blocked"}, w, "\"instance\"");
    auto file_entry = [&](const char* key, std::string& name, std::string& digest) {
        const json& f =
            object_of(member(inst, key, w, "\"instance\""), w, std::string("\"") + key + "\"");
        only_keys(f, {"file", "sha256"}, w, std::string("\"") + key + "\"");
        name = string_of(member(f, "file", w, std::string("\"") + key + "\""), w, "the file name");
        digest = string_of(member(f, "sha256", w, std::string("\"") + key + "\""), w, "the digest");
        if (!is_hex_digest(digest))
            fail(w, std::string("the ") + key + " digest must be 64 lower-case hex digits, not \"" +
                        shown(digest) + "\"");
    };
    file_entry("map", out.map_file, out.map_sha256);
    file_entry("scen", out.scen_file, out.scen_sha256);
    out.k = integer(member(inst, "k", w, "\"instance\""), w, "\"k\"", 1, kMaxValue);
    out.blocked = string_of(member(inst, "blocked", w, "\"instance\""), w, "\"blocked\"");
    for (char c : out.blocked)
        if (std::string_view("@OTWGS").find(c) == std::string_view::npos)
            fail(w, "the blocked set \"" + shown(out.blocked) +
                        "\" has characters outside \"@OTWGS\"");
    const json& claim = object_of(member(h, "claim", w, "the header"), w, "\"claim\"");
    const std::string& kind =
        string_of(member(claim, "kind", w, "\"claim\""), w, "the claim's kind");
    if (kind == "optimal") {
        only_keys(claim, {"kind", "soc", "plan"}, w, "\"claim\"");
        out.optimal = true;
        out.claim =
            integer(member(claim, "soc", w, "\"claim\""), w, "the claimed SOC", 0, kMaxValue);
        const json& plan = list_of(member(claim, "plan", w, "\"claim\""), w, "the plan");
        for (const json& p : plan) {
            Path path;
            for (const json& c : list_of(p, w, "a path of the plan"))
                path.push_back(cell_of(c, w, "a cell of the plan"));
            out.plan.paths.push_back(std::move(path));
        }
    } else if (kind == "lower_bound") {
        only_keys(claim, {"kind", "bound"}, w, "\"claim\"");
        out.claim =
            integer(member(claim, "bound", w, "\"claim\""), w, "the claimed bound", 0, kMaxValue);
    } else {
        fail(w, "unknown claim kind \"" + shown(kind) +
                    "\" (expected \"optimal\" or \"lower_bound\")");
    }
    return out;
}

Certificate read_certificate(std::string_view text, const std::string& file, Header header,
                             const Instance& instance, const CertifyOptions& options) {
    const std::vector<CertLine> lines = split_lines(text, file);
    Reader reader(file, std::move(header), instance, options);
    return reader.read(lines);
}

}  // namespace mapfv::cert
