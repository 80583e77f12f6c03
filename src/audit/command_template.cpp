// Command templates of the audits (audit/command_template.hpp).
#include "audit/command_template.hpp"

#include <stdexcept>

namespace hocbs::audit {

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t pos = s.find(from); pos != std::string::npos;
         pos = s.find(from, pos + to.size()))
        s.replace(pos, from.size(), to);
    return s;
}

std::string expand_template(const std::string& tmpl,
                            const std::map<std::string, std::string>& values) {
    std::string out;
    for (std::size_t i = 0; i < tmpl.size(); ++i) {
        const char c = tmpl[i];
        if ((c == '{' || c == '}') && i + 1 < tmpl.size() && tmpl[i + 1] == c) {
            out += c;
            ++i;
            continue;
        }
        if (c != '{') {
            out += c;
            continue;
        }
        const std::size_t close = tmpl.find('}', i);
        if (i > 0 && tmpl[i - 1] == '$') {  // ${NAME}: the shell's own expansion, kept as written
            const std::size_t end = close == std::string::npos ? tmpl.size() : close + 1;
            out.append(tmpl, i, end - i);
            i = end - 1;
            continue;
        }
        if (close == std::string::npos)
            throw std::invalid_argument(
                "an unclosed '{' in the command template (write {{ for a brace)");
        const std::string name = tmpl.substr(i + 1, close - i - 1);
        const auto it = values.find(name);
        if (it == values.end()) {
            std::string known;
            for (const auto& [k, v] : values) known += (known.empty() ? "{" : " {") + k + "}";
            throw std::invalid_argument("unknown placeholder {" + name +
                                        "} in the command template (placeholders: " + known +
                                        "; {{ and }} for literal braces)");
        }
        out += it->second;
        i = close;
    }
    return out;
}

}  // namespace hocbs::audit
