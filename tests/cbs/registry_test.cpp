// The split-rule registry keeps the chain code -> rule -> theorem honest: every rule the
// solver can split with names Coq theorems that exist in proofs/ and that Assumptions.v
// prints, so that the ctest proofs_closed checks each is closed under the global
// context (no axiom, no admitted step). A renamed or deleted theorem fails here.
#include <catch2/catch.hpp>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cbs/split_rules.hpp"
#include "ct/proof_log.hpp"

using namespace hocbs;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Names of Theorem/Lemma/Corollary/Definition declarations in proofs/*.v, and the names
// printed by Assumptions.v.
struct Proofs {
    std::set<std::string> declared, printed;
};

// The identifier after `word` (and blanks) at `at` in `text`, or "".
std::string name_after(const std::string& text, std::size_t at, std::size_t len) {
    std::size_t i = at + len;
    if (i >= text.size() || (text[i] != ' ' && text[i] != '\t')) return "";
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    const std::size_t b = i;
    while (i < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_' || text[i] == '\''))
        ++i;
    return text.substr(b, i - b);
}

Proofs scan_proofs() {
    Proofs p;
    const fs::path dir = fs::path(HOCBS_SOURCE_DIR) / "proofs";
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".v") continue;
        const std::string text = read(e.path());
        // Declarations at the start of a line (after blanks).
        for (const char* word : {"Theorem", "Lemma", "Corollary", "Proposition"}) {
            for (std::size_t at = text.find(word); at != std::string::npos;
                 at = text.find(word, at + 1)) {
                std::size_t b = at;
                while (b > 0 && (text[b - 1] == ' ' || text[b - 1] == '\t')) --b;
                if (b > 0 && text[b - 1] != '\n') continue;
                const std::string name = name_after(text, at, std::strlen(word));
                if (!name.empty()) p.declared.insert(name);
            }
        }
        if (e.path().filename() == "Assumptions.v") {
            const std::string word = "Print Assumptions";
            for (std::size_t at = text.find(word); at != std::string::npos;
                 at = text.find(word, at + 1)) {
                const std::string name = name_after(text, at, word.size());
                if (!name.empty()) p.printed.insert(name);
            }
        }
    }
    return p;
}

}  // namespace

TEST_CASE(
    "registry: every rule's theorems exist in proofs/ and are checked closed by Assumptions.v") {
    const Proofs proofs = scan_proofs();
    REQUIRE(proofs.declared.size() > 50);
    REQUIRE(proofs.printed.size() > 50);
    std::set<std::string> names;
    for (const SplitRule* rule : all_split_rules()) {
        INFO(rule->name);
        CHECK(names.insert(rule->name).second);  // one entry per rule
        for (const std::string& theorem : rule->theorems) {
            INFO(theorem);
            CHECK(proofs.declared.count(theorem) == 1);
            CHECK(proofs.printed.count(theorem) == 1);
        }
        // A rule the certificate checker accepts rests on a proof of completeness.
        if (rule->certified) {
            CHECK(rule->safe);
            bool complete = false;
            for (const std::string& t : rule->theorems)
                complete = complete || t.find("complete") != std::string::npos ||
                           t.find("corrected") != std::string::npos;
            CHECK(complete);
        }
        // An unsafe reproduction names the refutation it reproduces (but the test-only one).
        if (!rule->safe && rule->name != "unsafe_dropped_constraint")
            CHECK(!rule->theorems.empty());
    }
}

TEST_CASE("registry: a missing theorem would be caught") {
    // The scan itself has teeth: a name that is not in proofs/ is reported missing.
    const Proofs proofs = scan_proofs();
    CHECK(proofs.declared.count("cbs_split_vertex_sound") == 0);  // the name the code once used
    CHECK(proofs.declared.count("cbs_vertex_split_complete") == 1);
    CHECK(proofs.printed.count("corridor_split_complete") == 1);
}

TEST_CASE("proof log: SHA-256 of the FIPS 180-4 test vectors") {
    CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256_hex(std::string(1000000, 'a')) ==
          "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
