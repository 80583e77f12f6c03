// Running other programs for the audits (process.hpp).
#include "audit/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "process/child_processes.hpp"

namespace hocbs::audit {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
    const bool plain = !s.empty() && s.find_first_not_of(
                                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                         "0123456789_./-+=:,@%") == std::string::npos;
    if (plain) return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string read_small_file(const fs::path& file, std::size_t limit) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return "";
    std::string out(limit, '\0');
    in.read(out.data(), static_cast<std::streamsize>(limit));
    out.resize(static_cast<std::size_t>(in.gcount()));
    return out;
}

// The last non-empty line of a file (for messages), at most 200 characters.
std::string last_line(const fs::path& file) {
    std::istringstream in(read_small_file(file));
    std::string line, last;
    while (std::getline(in, line))
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    if (!last.empty() && last.back() == '\r') last.pop_back();
    return last.size() > 200 ? last.substr(0, 200) + "..." : last;
}

void write_text(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(file.string() + ": cannot write file");
}


ProcessOutcome run_shell(const std::string& command, const fs::path& out_file, const fs::path& err_file,
                         double deadline_s) {
    const std::string out_name = out_file.string(), err_name = err_file.string();
    const auto started = std::chrono::steady_clock::now();
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        ::setpgid(0, 0);
        if (!children::die_with_parent(parent)) ::_exit(127);
        const int out = ::open(out_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(err_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int in = ::open("/dev/null", O_RDONLY);
        if (out >= 0) ::dup2(out, 1);
        if (err >= 0) ::dup2(err, 2);
        if (in >= 0) ::dup2(in, 0);
        ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::setpgid(pid, pid);  // also here: no race with the child's own call
    children::add(-pid);  // if hocbs is stopped, the whole group goes with it
    ProcessOutcome r;
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
    int sleep_us = 500;
    for (;;) {
        siginfo_t info{};
        // WNOWAIT: the child stays a zombie, so its pid (the group id) is not reused
        // before the group has been killed.
        const int rc = ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT);
        if (rc == 0 && info.si_pid == pid) break;
        if (rc < 0 && errno != EINTR) break;
        if (elapsed() > deadline_s) {
            r.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(sleep_us));
        sleep_us = std::min(sleep_us * 2, 20000);
    }
    ::kill(-pid, SIGKILL);
    children::remove(-pid);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.runtime_s = elapsed();
    if (WIFSIGNALED(status)) {
        r.signaled = true;
        r.code = WTERMSIG(status);
    } else if (WIFEXITED(status)) {
        r.code = WEXITSTATUS(status);
    }
    return r;
}

std::string signal_name(int sig) {
    const char* name = ::strsignal(sig);
    return "signal " + std::to_string(sig) + (name ? std::string(" (") + name + ")" : std::string());
}


std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
        s.replace(pos, from.size(), to);
    return s;
}

std::string expand_template(const std::string& tmpl, const std::map<std::string, std::string>& values) {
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
            throw std::invalid_argument("an unclosed '{' in the command template (write {{ for a brace)");
        const std::string name = tmpl.substr(i + 1, close - i - 1);
        const auto it = values.find(name);
        if (it == values.end()) {
            std::string known;
            for (const auto& [k, v] : values) known += (known.empty() ? "{" : " {") + k + "}";
            throw std::invalid_argument("unknown placeholder {" + name + "} in the command template (placeholders: " +
                                        known + "; {{ and }} for literal braces)");
        }
        out += it->second;
        i = close;
    }
    return out;
}

std::string tail_lines(const fs::path& file, int lines) {
    std::istringstream in(read_small_file(file));
    std::vector<std::string> kept;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        kept.push_back(line);
        if (static_cast<int>(kept.size()) > lines) kept.erase(kept.begin());
    }
    std::string out;
    for (const std::string& l : kept) out += (out.empty() ? "" : " | ") + l;
    return out.size() > 600 ? out.substr(out.size() - 600) : out;
}

}  // namespace hocbs::audit
