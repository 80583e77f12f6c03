// The hostile-input suite's runner: reads a table of cases (tests/cli/hostile/cases.json:
// a command, its expected exit code, a fragment of its stderr or stdout, the files that
// must be unchanged afterwards, a time bound) and runs each in a fresh folder holding a
// copy of the fixtures, under /bin/sh, killing it if it hangs. Numeric options are
// expanded into one case per option and bad value. Prints one line per case and every
// failure in full; exit 0 when all pass. docs/input.md lists what the cases cover.
//
//   hostile_runner CASES.json --hocbs BIN --validate BIN --fixtures DIR
//                  [--group G] [--case NAME] [--groups G1,G2,...] [--shard I/N] [--list]
//                  [--sanitized]
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Case {
    std::string group, name, setup, cmd, stderr_has, stdout_has, stderr_lacks, stdout_lacks;
    std::vector<int> exits;
    std::vector<std::string> unchanged;  // empty: every fixture file
    bool all_fixtures_unchanged = true;
    bool one_line = true;      // with exit 2: exactly one line on stderr
    double max_seconds = 0;    // 0: no bound (only the hang timeout)
    double timeout_s = 60;     // killed (and failed as a hang) after this
    long long max_rss_mb = 0;  // 0: not checked
    bool skip_sanitized = false;
};

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

std::string shell_quote(const std::string& s) { return "'" + replace_all(s, "'", "'\\''") + "'"; }

std::vector<Case> load(const json& j) {
    std::vector<Case> cases;
    for (const json& c : j.at("cases")) {
        Case k;
        k.group = c.at("group");
        k.name = c.at("name");
        k.cmd = c.at("cmd");
        k.setup = c.value("setup", "");
        if (c.at("exit").is_array()) {
            for (const json& e : c.at("exit")) k.exits.push_back(e);
        } else {
            k.exits.push_back(c.at("exit"));
        }
        k.stderr_has = c.value("stderr", "");
        k.stdout_has = c.value("stdout", "");
        k.stderr_lacks = c.value("stderr_lacks", "");
        k.stdout_lacks = c.value("stdout_lacks", "");
        if (c.contains("unchanged")) {
            for (const json& f : c.at("unchanged")) k.unchanged.push_back(f);
            k.all_fixtures_unchanged = false;
        }
        k.all_fixtures_unchanged = c.value("all_fixtures_unchanged", k.all_fixtures_unchanged);
        k.one_line = c.value("one_line", true);
        k.max_seconds = c.value("max_seconds", 0.0);
        k.timeout_s = c.value("timeout", 60.0);
        k.max_rss_mb = c.value("max_rss_mb", 0LL);
        k.skip_sanitized = c.value("skip_sanitized", false);
        cases.push_back(std::move(k));
    }
    // Every numeric option of every subcommand, with every bad value.
    std::vector<std::string> bad;
    for (const json& v : j.at("numeric_bad")) bad.push_back(v);
    for (const json& n : j.at("numeric")) {
        std::vector<std::string> values = bad;
        for (const json& v : n.value("extra_bad", json::array())) values.push_back(v);
        const std::string option = n.at("option");
        const std::string shown = n.value("named", option);
        for (const std::string& v : values) {
            Case k;
            k.group = "numbers";
            k.name = std::string(n.at("cmd")).substr(0, std::string(n.at("cmd")).find(" -")) + " " +
                     option + " " + (v.empty() ? "''" : v);
            k.name = replace_all(replace_all(k.name, "{hocbs} ", "hocbs "), "{validate} ",
                                 "mapf-validate ");
            k.cmd = std::string(n.at("cmd")) + " " + option + " " + shell_quote(v);
            k.exits = {2};
            k.stderr_has = shown + ": expected ";
            k.stderr_lacks = "179769313486";
            cases.push_back(std::move(k));
        }
    }
    return cases;
}

struct Outcome {
    int exit = -1;
    bool hung = false;
    double seconds = 0;
    long long max_rss_kb = 0;
    std::string out, err;
};

Outcome run_shell(const std::string& command, const fs::path& dir, double timeout_s) {
    const fs::path out_file = dir / ".stdout", err_file = dir / ".stderr";
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setpgid(0, 0);
        if (::chdir(dir.c_str()) != 0) ::_exit(126);
        const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int in = ::open("/dev/null", O_RDONLY);
        ::dup2(out, 1);
        ::dup2(err, 2);
        ::dup2(in, 0);
        ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::setpgid(pid, pid);
    Outcome o;
    int status = 0;
    for (;;) {
        rusage usage{};
        const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
        o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (done == pid) {
            o.max_rss_kb = usage.ru_maxrss;
            break;
        }
        if (o.seconds > timeout_s) {
            ::kill(-pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            o.hung = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(-pid, SIGKILL);  // leftovers of the group
    // (wait4's ru_maxrss is the largest of the shell and the processes it waited for.)
    o.exit = WIFEXITED(status) ? WEXITSTATUS(status)
                               : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    o.out = read(out_file);
    o.err = read(err_file);
    fs::remove(out_file);
    fs::remove(err_file);
    return o;
}

std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) {
        std::error_code ec;
        if (e.is_regular_file(ec) && !e.is_symlink(ec))
            files[e.path().filename().string()] = read(e.path());
    }
    return files;
}

std::string excerpt(const std::string& s) { return s.size() > 600 ? s.substr(0, 600) + "..." : s; }

// Runs one case; returns "" when it passes, else what went wrong.
std::string run_case(const Case& c, const std::map<std::string, std::string>& vars,
                     const fs::path& fixtures, const fs::path& root, int index) {
    const fs::path dir = root / ("case-" + std::to_string(index));
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(fixtures))
        fs::copy(e.path(), dir / e.path().filename(), fs::copy_options::recursive);
    auto expand = [&](std::string s) {
        for (const auto& [k, v] : vars) s = replace_all(s, k, v);
        return s;
    };
    if (!c.setup.empty()) {
        const Outcome s = run_shell(expand(c.setup), dir, 60);
        if (s.exit != 0)
            return "setup failed (exit " + std::to_string(s.exit) + "): " + excerpt(s.err);
    }
    const std::map<std::string, std::string> before = snapshot(dir);
    const Outcome o = run_shell(expand(c.cmd), dir, c.timeout_s);
    std::vector<std::string> problems;
    if (o.hung) problems.push_back("hung: killed after " + std::to_string(c.timeout_s) + " s");
    bool exit_ok = false;
    for (int e : c.exits) exit_ok = exit_ok || e == o.exit;
    if (!o.hung && !exit_ok) {
        std::string want;
        for (int e : c.exits) want += (want.empty() ? "" : " or ") + std::to_string(e);
        problems.push_back("exit code " + std::to_string(o.exit) + ", expected " + want);
    }
    if (!c.stderr_has.empty() && o.err.find(expand(c.stderr_has)) == std::string::npos)
        problems.push_back("stderr lacks '" + expand(c.stderr_has) + "'");
    if (!c.stdout_has.empty() && o.out.find(expand(c.stdout_has)) == std::string::npos)
        problems.push_back("stdout lacks '" + expand(c.stdout_has) + "'");
    if (!c.stderr_lacks.empty() && o.err.find(c.stderr_lacks) != std::string::npos)
        problems.push_back("stderr has '" + c.stderr_lacks + "'");
    if (!c.stdout_lacks.empty() && o.out.find(c.stdout_lacks) != std::string::npos)
        problems.push_back("stdout has '" + c.stdout_lacks + "'");
    if (c.one_line && o.exit == 2 && std::count(o.err.begin(), o.err.end(), '\n') != 1)
        problems.push_back("stderr is not exactly one line");
    if (o.err.find("AddressSanitizer") != std::string::npos ||
        o.err.find("runtime error:") != std::string::npos ||
        o.err.find("terminate called") != std::string::npos)
        problems.push_back("crashed (sanitizer report or uncaught exception)");
    if (c.max_seconds > 0 && o.seconds > c.max_seconds)
        problems.push_back("took " + std::to_string(o.seconds) + " s, more than " +
                           std::to_string(c.max_seconds));
    if (c.max_rss_mb > 0 && o.max_rss_kb > c.max_rss_mb * 1024)
        problems.push_back("peak memory " + std::to_string(o.max_rss_kb / 1024) +
                           " MB, more than " + std::to_string(c.max_rss_mb));
    const std::map<std::string, std::string> after = snapshot(dir);
    std::vector<std::string> watched = c.unchanged;
    if (c.all_fixtures_unchanged)
        for (const auto& e : fs::directory_iterator(fixtures))
            watched.push_back(e.path().filename().string());
    for (const std::string& f : watched) {
        const auto b = before.find(f), a = after.find(f);
        if (b == before.end()) continue;  // not a regular file before (a link, a FIFO)
        if (a == after.end())
            problems.push_back(f + " was removed");
        else if (a->second != b->second)
            problems.push_back(f + " was changed");
    }
    std::string report;
    for (const std::string& p : problems) report += "\n    " + p;
    if (!report.empty())
        report += "\n    command: " + expand(c.cmd) + "\n    exit " + std::to_string(o.exit) +
                  ", " + std::to_string(o.seconds) + " s\n    stdout: " + excerpt(o.out) +
                  "\n    stderr: " + excerpt(o.err);
    std::error_code ec;
    fs::remove_all(dir, ec);
    return report;
}

}  // namespace

int main(int argc, char** argv) {
    std::string cases_file, group, only, groups, shard;
    std::map<std::string, std::string> vars;
    fs::path fixtures;
    bool list = false, sanitized = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "hostile_runner: " << a << " needs a value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--hocbs")
            vars["{hocbs}"] = fs::absolute(next()).string();
        else if (a == "--validate")
            vars["{validate}"] = fs::absolute(next()).string();
        else if (a == "--fixtures")
            fixtures = fs::absolute(next());
        else if (a == "--group")
            group = next();
        else if (a == "--shard")
            shard = next();
        else if (a == "--case")
            only = next();
        else if (a == "--groups")
            groups = "," + next() + ",";
        else if (a == "--list")
            list = true;
        else if (a == "--sanitized")
            sanitized = true;
        else
            cases_file = a;
    }
    std::vector<Case> cases;
    try {
        cases = load(json::parse(read(cases_file)));
    } catch (const std::exception& e) {
        std::cerr << "hostile_runner: " << cases_file << ": " << e.what() << '\n';
        return 2;
    }
    vars["{fixtures}"] = fixtures.string();
    std::set<std::string> names;
    for (const Case& c : cases) {
        if (!names.insert(c.name).second) {
            std::cerr << "hostile_runner: two cases are named '" << c.name << "'\n";
            return 2;
        }
        if (!groups.empty() && groups.find("," + c.group + ",") == std::string::npos) {
            std::cerr << "hostile_runner: case '" << c.name << "' is in group '" << c.group
                      << "', which no ctest entry runs (tests/cli/CMakeLists.txt)\n";
            return 2;
        }
    }
    if (list) {
        std::map<std::string, int> per_group;
        for (const Case& c : cases) {
            std::cout << c.group << ": " << c.name << '\n';
            ++per_group[c.group];
        }
        for (const auto& [g, n] : per_group) std::cout << g << ": " << n << " cases\n";
        std::cout << cases.size() << " cases in all\n";
        return 0;
    }
    std::string tmpl = (fs::temp_directory_path() / "hocbs-hostile-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) {
        std::cerr << "hostile_runner: cannot make a work folder\n";
        return 2;
    }
    const fs::path root = tmpl;
    // --shard I/N: the I-th of N interleaved parts of the selected cases (ctest runs the
    // parts side by side).
    std::size_t shard_index = 0, shard_count = 1;
    if (!shard.empty()) {
        const auto slash = shard.find('/');
        try {
            shard_index = std::stoul(shard.substr(0, slash)) - 1;
            shard_count = std::stoul(shard.substr(slash + 1));
        } catch (const std::exception&) {
            shard_count = 0;
        }
        if (slash == std::string::npos || shard_count == 0 || shard_index >= shard_count) {
            std::cerr << "hostile_runner: --shard: expected I/N with 1 <= I <= N, got '" << shard
                      << "'\n";
            return 2;
        }
    }
    int passed = 0, failed = 0, skipped = 0, index = 0;
    std::size_t selected = 0;
    for (const Case& c : cases) {
        if (!group.empty() && c.group != group) continue;
        if (!only.empty() && c.name != only) continue;
        if (selected++ % shard_count != shard_index) continue;
        if (c.skip_sanitized && sanitized) {
            std::cout << "SKIP " << c.name << " (not under sanitizers)\n";
            ++skipped;
            continue;
        }
        const std::string problems = run_case(c, vars, fixtures, root, ++index);
        if (problems.empty()) {
            std::cout << "ok   " << c.name << '\n';
            ++passed;
        } else {
            std::cout << "FAIL " << c.name << problems << '\n';
            ++failed;
        }
    }
    std::error_code ec;
    fs::remove_all(root, ec);
    std::cout << passed << " passed, " << failed << " failed, " << skipped << " skipped\n";
    if (passed + failed == 0 && skipped == 0) {
        std::cout << "no case matched\n";
        return 1;
    }
    return failed == 0 ? 0 : 1;
}
