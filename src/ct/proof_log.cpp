// The certificate writer (proof_log.hpp) and SHA-256 (FIPS 180-4).
#include "ct/proof_log.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace hocbs {

namespace {

using json = nlohmann::ordered_json;

// The records are many (a node per line, 10^5 and more) and written while the search
// runs, so they are built by hand rather than through a JSON library.
void put(std::string& out, long long x) {
    char buf[24];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    out.append(buf, end);
}

void put_cell(std::string& out, const Grid& grid, Cell c) {
    const Point p = grid.point(c);
    out += '[';
    put(out, p.x);
    out += ',';
    put(out, p.y);
    out += ']';
}

// A time at or past kForever means "for ever": null.
void put_time(std::string& out, int t) {
    if (t >= kForever)
        out += "null";
    else
        put(out, t);
}

void put_constraint(std::string& out, const Constraint& c, const Grid& grid,
                    const std::vector<int>& agents) {
    const int a = agents.at(static_cast<std::size_t>(c.agent));
    auto head = [&](const char* kind) {
        out += "[\"";
        out += kind;
        out += "\",";
        put(out, a);
    };
    switch (c.kind) {
        case ConstraintKind::kVertex:
        case ConstraintKind::kPositive:
            head(c.kind == ConstraintKind::kVertex ? "vertex" : "positive");
            out += ',';
            put_cell(out, grid, c.cell);
            out += ',';
            put(out, c.t);
            break;
        case ConstraintKind::kEdge:
        case ConstraintKind::kBarrier:
            head(c.kind == ConstraintKind::kEdge ? "edge" : "barrier");
            out += ',';
            put_cell(out, grid, c.cell);
            out += ',';
            put_cell(out, grid, c.cell2);
            out += ',';
            put(out, c.t);
            break;
        case ConstraintKind::kRange:
            head("range");
            out += ',';
            put_cell(out, grid, c.cell);
            out += ',';
            put(out, c.t);
            out += ',';
            put_time(out, c.t2);
            break;
        case ConstraintKind::kLengthMax:
        case ConstraintKind::kLengthMin:
            head(c.kind == ConstraintKind::kLengthMax ? "length_max" : "length_min");
            out += ',';
            put(out, c.t);
            break;
    }
    out += ']';
}

// A binding name (identifier characters only, from the rule modules) as a JSON key.
void put_key(std::string& out, std::string_view name, bool& first) {
    if (!first) out += ',';
    first = false;
    out += '"';
    out += name;
    out += "\":";
}

}  // namespace

ProofLog::ProofLog(const Instance& instance, std::string blocked)
    : instance_(instance), blocked_(std::move(blocked)), spill_(std::tmpfile()) {
    if (!spill_) throw std::runtime_error("proof log: cannot create a temporary file");
}

ProofLog::~ProofLog() {
    if (spill_) std::fclose(spill_);
}

void ProofLog::flush() {
    if (!buffer_.empty() &&
        std::fwrite(buffer_.data(), 1, buffer_.size(), spill_) != buffer_.size())
        throw std::runtime_error("proof log: cannot write the temporary file");
    buffer_.clear();
}

int ProofLog::new_tree() { return next_tree_++; }

void ProofLog::begin_tree(int tree, const std::vector<int>& agents, long long claim) {
    tree_ = tree;
    tree_agents_ = agents;
    std::string& out = buffer_;
    out += "{\"tree\":";
    put(out, tree);
    out += ",\"agents\":[";
    for (std::size_t i = 0; i < agents.size(); ++i) {
        if (i) out += ',';
        put(out, agents[i]);
    }
    out += "],\"claim\":";
    put(out, claim);
    out += "}\n";
    ++records_;
}

void ProofLog::add_node(const ProofNode& n, const Grid& grid) {
    const std::vector<int>& agents = tree_agents_;
    const int tree = tree_;
    std::string& out = buffer_;
    {
        out += "{\"node\":";
        put(out, n.id);
        out += ",\"tree\":";
        put(out, tree);
        out += ",\"parent\":";
        if (n.parent < 0)
            out += "null";
        else
            put(out, n.parent);
        out += ",\"add\":[";
        for (std::size_t i = 0; i < n.add->size(); ++i) {
            if (i) out += ',';
            put_constraint(out, (*n.add)[i], grid, agents);
        }
        out += ']';
        if (n.bound >= 0) {
            out += ",\"bound\":";
            put(out, n.bound);
        }
        if (n.h && !n.h->empty()) {
            out += ",\"h\":[";
            for (std::size_t k = 0; k < n.h->size(); ++k) {
                const HeuristicEdge& e = (*n.h)[k];
                const int i = agents.at(static_cast<std::size_t>(e.i)),
                          j = agents.at(static_cast<std::size_t>(e.j));
                if (k) out += ',';
                out += '[';
                put(out, std::min(i, j));
                out += ',';
                put(out, std::max(i, j));
                out += ',';
                put(out, e.w);
                out += ",{";
                bool first = true;
                if (e.dependent) {
                    put_key(out, "dependent", first);
                    out += "true";
                }
                if (e.tree >= 0) {
                    put_key(out, "tree", first);
                    put(out, e.tree);
                }
                out += "}]";
            }
            out += ']';
        }
        if (n.rule) {
            out += ",\"split\":{\"rule\":\"";
            out += n.rule->name;
            out += "\",\"binding\":{";
            bool first = true;
            for (const auto& [name, a] : n.witness->agents) {
                put_key(out, name, first);
                put(out, agents.at(static_cast<std::size_t>(a)));
            }
            for (const auto& [name, x] : n.witness->numbers) {
                put_key(out, name, first);
                put(out, x);
            }
            for (const auto& [name, c] : n.witness->cells) {
                put_key(out, name, first);
                put_cell(out, grid, c);
            }
            for (const auto& [name, list] : n.witness->chains) {
                put_key(out, name, first);
                out += '[';
                for (std::size_t i = 0; i < list.size(); ++i) {
                    if (i) out += ',';
                    put_cell(out, grid, list[i]);
                }
                out += ']';
            }
            out += "},\"children\":[";
            for (std::size_t i = 0; i < n.children->size(); ++i) {
                if (i) out += ',';
                put(out, (*n.children)[i]);
            }
            out += "]}";
        }
        out += "}\n";
        ++records_;
    }
    if (buffer_.size() > (std::size_t{1} << 20)) flush();
}

void ProofLog::claim_optimal(long long soc, const Plan& plan) {
    json paths = json::array();
    for (const Path& p : plan) {
        json cells = json::array();
        for (Cell c : p) cells.push_back({instance_.grid.point(c).x, instance_.grid.point(c).y});
        paths.push_back(std::move(cells));
    }
    claim_ = json{{"kind", "optimal"}, {"soc", soc}, {"plan", std::move(paths)}}.dump();
}

void ProofLog::set_input_texts(const std::string& map_name, std::string_view map_text,
                               const std::string& scen_name, std::string_view scen_text) {
    map_name_ = map_name;
    map_sha_ = sha256_hex(map_text);
    scen_name_ = scen_name;
    scen_sha_ = sha256_hex(scen_text);
}

void ProofLog::claim_lower_bound(long long bound) {
    claim_ = json{{"kind", "lower_bound"}, {"bound", bound}}.dump();
}

void ProofLog::write(std::ostream& out, const std::string& solver) {
    write(
        [&](std::string_view piece) {
            out.write(piece.data(), static_cast<std::streamsize>(piece.size()));
        },
        solver);
}

void ProofLog::write(const std::function<void(std::string_view)>& sink, const std::string& solver) {
    auto file = [](const std::string& path) {
        std::string name = path;
        if (const auto slash = name.find_last_of('/'); slash != std::string::npos)
            name = name.substr(slash + 1);
        return json{{"file", name}, {"sha256", sha256_of_file(path)}};
    };
    json header = {
        {"format", "hocbs-certificate"},
        {"version", 1},
        {"solver", solver},
        {"instance",
         {{"map", map_sha_.empty() ? file(instance_.map_file)
                                   : json{{"file", map_name_}, {"sha256", map_sha_}}},
          {"scen", scen_sha_.empty() ? file(instance_.scen_file)
                                     : json{{"file", scen_name_}, {"sha256", scen_sha_}}},
          {"k", instance_.num_agents()},
          {"blocked", blocked_}}}};
    header["claim"] = json::parse(claim_.empty() ? std::string("{}") : claim_);
    sink(header.dump() + "\n");
    // The records, from the spill file (read back through a second handle on it).
    flush();
    std::fflush(spill_);
    std::rewind(spill_);
    std::vector<char> chunk(std::size_t{1} << 20);
    for (;;) {
        const std::size_t got = std::fread(chunk.data(), 1, chunk.size(), spill_);
        if (got == 0) break;
        sink(std::string_view(chunk.data(), got));
    }
    std::fseek(spill_, 0, SEEK_END);
    sink(json{{"end", {{"records", records_}}}}.dump() + "\n");
}

// ---------------------------------------------------------------------- SHA-256

namespace {

constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

class Sha256 {
  public:
    void update(std::string_view data) {
        for (const char c : data) {
            block_[fill_++] = static_cast<unsigned char>(c);
            if (fill_ == 64) {
                compress();
                fill_ = 0;
            }
        }
        bits_ += static_cast<std::uint64_t>(data.size()) * 8;
    }
    std::string hex() {
        const std::uint64_t bits = bits_;
        const char one = static_cast<char>(0x80);
        update(std::string_view(&one, 1));
        const char zero = 0;
        while (fill_ != 56) update(std::string_view(&zero, 1));
        for (int i = 7; i >= 0; --i) {
            const char b = static_cast<char>((bits >> (8 * i)) & 0xff);
            update(std::string_view(&b, 1));
        }
        static const char* digits = "0123456789abcdef";
        std::string out;
        for (const std::uint32_t h : h_)
            for (int i = 7; i >= 0; --i) out += digits[(h >> (4 * i)) & 0xf];
        return out;
    }

  private:
    static std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
    void compress() {
        std::uint32_t w[64];
        for (int i = 0; i < 16; ++i)
            w[i] = (std::uint32_t{block_[4 * i]} << 24) | (std::uint32_t{block_[4 * i + 1]} << 16) |
                   (std::uint32_t{block_[4 * i + 2]} << 8) | std::uint32_t{block_[4 * i + 3]};
        for (int i = 16; i < 64; ++i) {
            const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
            const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16] + s0 + w[i - 7] + s1;
        }
        std::uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6],
                      h = h_[7];
        for (int i = 0; i < 64; ++i) {
            const std::uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) +
                                     ((e & f) ^ (~e & g)) + kRound[i] + w[i];
            const std::uint32_t t2 =
                (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
            h = g;
            g = f;
            f = e;
            e = d + t1;
            d = c;
            c = b;
            b = a;
            a = t1 + t2;
        }
        h_[0] += a, h_[1] += b, h_[2] += c, h_[3] += d, h_[4] += e, h_[5] += f, h_[6] += g,
            h_[7] += h;
    }
    std::array<std::uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                       0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    std::array<unsigned char, 64> block_{};
    std::size_t fill_ = 0;
    std::uint64_t bits_ = 0;
};

}  // namespace

std::string sha256_hex(std::string_view bytes) {
    Sha256 s;
    s.update(bytes);
    return s.hex();
}

std::string sha256_of_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "";
    Sha256 s;
    char buf[1 << 16];
    while (in) {
        in.read(buf, sizeof buf);
        s.update(std::string_view(buf, static_cast<std::size_t>(in.gcount())));
    }
    return s.hex();
}

}  // namespace hocbs
