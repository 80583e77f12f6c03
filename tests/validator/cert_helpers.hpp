// Helpers of the certificate tests: the hand-written certificates of data/cert/ as
// lines, mutations of them, and a call of the checker on the instance they name.
#pragma once

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mapfv/certify.hpp"
#include "mapfv/certify/sha256.hpp"
#include "mapfv/grid.hpp"

namespace ctest {

inline std::string data_dir() { return std::string(MAPFV_TEST_DATA) + "/cert/"; }

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in.good());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A tiny instance of data/cert/: its map and scenario bytes and k.
struct Inst {
    std::string name;
    std::size_t k = 2;
    std::string map() const { return slurp(data_dir() + name + ".map"); }
    std::string scen() const { return slurp(data_dir() + name + ".scen"); }
};

/// A certificate as lines (no line breaks inside).
struct Cert {
    Inst inst;
    std::vector<std::string> lines;

    std::string text() const {
        std::string t;
        for (const auto& l : lines) t += l + "\n";
        return t;
    }
    /// Replaces the first occurrence of `from` in line `i` (which must contain it).
    Cert& replace(std::size_t i, const std::string& from, const std::string& to) {
        REQUIRE(i < lines.size());
        const auto at = lines[i].find(from);
        INFO("line " << i << " lacks " << from << ": " << lines[i]);
        REQUIRE(at != std::string::npos);
        lines[i].replace(at, from.size(), to);
        return *this;
    }
    /// The index of the first line containing `piece`.
    std::size_t line_with(const std::string& piece) const {
        for (std::size_t i = 0; i < lines.size(); ++i)
            if (lines[i].find(piece) != std::string::npos) return i;
        FAIL("no line contains " << piece);
        return 0;
    }
    Cert& replace_in(const std::string& piece, const std::string& from, const std::string& to) {
        return replace(line_with(piece), from, to);
    }
    Cert& drop(std::size_t i) {
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
        return *this;
    }
    Cert& insert(std::size_t i, std::string line) {
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), std::move(line));
        return *this;
    }
    /// Rewrites the end record with the right count (for mutations about something else).
    Cert& recount() {
        std::size_t n = 0;
        for (const auto& l : lines)
            if (l.find("{\"end\"") == std::string::npos &&
                l.find("\"format\"") == std::string::npos)
                ++n;
        for (auto& l : lines)
            if (l.find("{\"end\"") == 0) l = "{\"end\": {\"records\": " + std::to_string(n) + "}}";
        return *this;
    }
};

inline Cert load(const std::string& file, Inst inst) {
    Cert c{std::move(inst), {}};
    std::istringstream in(slurp(data_dir() + file));
    for (std::string l; std::getline(in, l);) c.lines.push_back(l);
    return c;
}

/// A certificate written in the test: the header for `inst` with `claim`, then the
/// records, then the end record with their count.
inline Cert written(Inst inst, const std::string& claim, std::vector<std::string> records) {
    Cert c{inst, {}};
    c.lines.push_back(
        "{\"format\": \"hocbs-certificate\", \"version\": 1, \"solver\": \"test\", \"instance\": "
        "{\"map\": "
        "{\"file\": \"" +
        inst.name + ".map\", \"sha256\": \"" + mapfv::cert::sha256_hex(inst.map()) +
        "\"}, \"scen\": {\"file\": \"" + inst.name + ".scen\", \"sha256\": \"" +
        mapfv::cert::sha256_hex(inst.scen()) + "\"}, \"k\": " + std::to_string(inst.k) +
        ", \"blocked\": \"@OTW\"}, \"claim\": " + claim + "}");
    for (auto& r : records) c.lines.push_back(std::move(r));
    c.lines.push_back("{\"end\": {\"records\": 0}}");
    c.recount();
    return c;
}

inline mapfv::cert::CertifyResult run(const Cert& c,
                                      const mapfv::cert::CertifyOptions& options = {}) {
    return mapfv::cert::certify(c.text(), "cert.jsonl", c.inst.map(), c.inst.name + ".map",
                                c.inst.scen(), c.inst.name + ".scen", c.inst.k, options);
}

/// The checker's one-line summary ("verified: ...", "rejected: ...").
inline std::string verdict(const Cert& c, const mapfv::cert::CertifyOptions& options = {}) {
    return run(c, options).summary();
}

}  // namespace ctest
