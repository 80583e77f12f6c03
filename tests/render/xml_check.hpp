// A small XML 1.0 well-formedness checker for the render tests: one root element,
// properly nested and matching tags, quoted attributes without duplicates, known
// entities only, no '<' or '&' in text. Counts the elements by name. Not a full
// parser (no DTD, no CDATA), enough for what the SVG writer produces.
#pragma once

#include <cctype>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace hocbs::test {

struct XmlCheck {
    bool ok = false;
    std::string error;                    // where and why, when !ok
    std::map<std::string, int> elements;  // element name -> count
    std::string root;
};

inline XmlCheck check_xml(std::string_view s) {
    XmlCheck r;
    std::size_t i = 0;
    std::vector<std::string> open;
    bool root_closed = false;
    auto fail = [&](const std::string& why) {
        r.ok = false;
        r.error = "offset " + std::to_string(i) + ": " + why;
        return r;
    };
    auto name_char = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
               c == '.';
    };
    auto entity_ok = [&](std::size_t& j) {  // s[j] == '&'
        const std::size_t semi = s.find(';', j);
        if (semi == std::string_view::npos || semi - j > 10) return false;
        const std::string_view e = s.substr(j + 1, semi - j - 1);
        bool good = e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos";
        if (!good && e.size() > 1 && e[0] == '#') {
            good = true;
            const bool hex = e[1] == 'x';
            for (std::size_t k = hex ? 2 : 1; k < e.size(); ++k)
                good = good && (hex ? std::isxdigit(static_cast<unsigned char>(e[k]))
                                    : std::isdigit(static_cast<unsigned char>(e[k])));
        }
        j = semi + 1;
        return good;
    };
    auto skip_space = [&] {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    };
    if (s.substr(0, 5) == "<?xml") {
        const std::size_t end = s.find("?>");
        if (end == std::string_view::npos) return fail("unterminated XML declaration");
        i = end + 2;
    }
    while (i < s.size()) {
        if (s[i] != '<') {
            if (s[i] == '&') {
                if (!entity_ok(i)) return fail("bad entity");
                continue;
            }
            if (open.empty() && !std::isspace(static_cast<unsigned char>(s[i])))
                return fail("text outside the root element");
            ++i;
            continue;
        }
        if (s.substr(i, 4) == "<!--") {
            const std::size_t end = s.find("-->", i + 4);
            if (end == std::string_view::npos) return fail("unterminated comment");
            i = end + 3;
            continue;
        }
        if (s.substr(i, 2) == "<?" || s.substr(i, 2) == "<!") return fail("unexpected markup");
        const bool closing = s.substr(i, 2) == "</";
        i += closing ? 2 : 1;
        const std::size_t n0 = i;
        while (i < s.size() && name_char(s[i])) ++i;
        const std::string name(s.substr(n0, i - n0));
        if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '-')
            return fail("bad element name");
        if (closing) {
            skip_space();
            if (i >= s.size() || s[i] != '>') return fail("bad closing tag </" + name);
            ++i;
            if (open.empty() || open.back() != name)
                return fail("</" + name + "> does not close <" +
                            (open.empty() ? std::string("nothing") : open.back()) + ">");
            open.pop_back();
            if (open.empty()) root_closed = true;
            continue;
        }
        if (root_closed || (open.empty() && !r.root.empty()))
            return fail("a second root element <" + name + ">");
        if (r.root.empty()) r.root = name;
        ++r.elements[name];
        std::set<std::string> attributes;
        while (true) {
            const std::size_t before = i;
            skip_space();
            if (i >= s.size()) return fail("unterminated tag <" + name);
            if (s[i] == '>') {
                ++i;
                open.push_back(name);
                break;
            }
            if (s.substr(i, 2) == "/>") {
                i += 2;
                if (open.empty()) root_closed = true;
                break;
            }
            if (i == before) return fail("no space before an attribute of <" + name + ">");
            const std::size_t a0 = i;
            while (i < s.size() && name_char(s[i])) ++i;
            const std::string attribute(s.substr(a0, i - a0));
            if (attribute.empty()) return fail("bad attribute in <" + name + ">");
            if (!attributes.insert(attribute).second)
                return fail("duplicate attribute " + attribute + " in <" + name + ">");
            skip_space();
            if (i >= s.size() || s[i] != '=')
                return fail("attribute " + attribute + " without '='");
            ++i;
            skip_space();
            if (i >= s.size() || (s[i] != '"' && s[i] != '\'')) return fail("unquoted attribute");
            const char q = s[i++];
            while (i < s.size() && s[i] != q) {
                if (s[i] == '<') return fail("'<' in an attribute value");
                if (s[i] == '&') {
                    if (!entity_ok(i)) return fail("bad entity in an attribute value");
                    continue;
                }
                ++i;
            }
            if (i >= s.size()) return fail("unterminated attribute value");
            ++i;
        }
    }
    if (!open.empty()) return fail("<" + open.back() + "> is not closed");
    if (r.root.empty()) return fail("no root element");
    r.ok = true;
    return r;
}

}  // namespace hocbs::test
