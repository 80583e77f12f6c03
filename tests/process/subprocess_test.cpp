// The one helper that runs other programs (process/subprocess.hpp): exit codes,
// signals, the deadline (the whole process group is killed), output files, the
// working directory, a program that cannot be run, the peak memory, shell quoting.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "io/text_files.hpp"
#include "process/subprocess.hpp"

using namespace hocbs;
namespace fs = std::filesystem;

namespace {

struct Scratch {
    fs::path dir;
    Scratch() {
        dir = fs::temp_directory_path() /
              ("hocbs-subprocess-test-" +
               std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
        fs::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

process::Outcome shell(const std::string& cmd, const Scratch& s, double deadline = 30) {
    return process::run_shell(cmd, s.dir / "out.txt", s.dir / "err.txt", deadline);
}

}  // namespace

TEST_CASE("subprocess: exit codes, signals and the two output files") {
    Scratch s;
    const process::Outcome ok = shell("echo hello; echo oops >&2", s);
    CHECK(ok.exited_ok());
    CHECK(read_small_file(s.dir / "out.txt") == "hello\n");
    CHECK(read_small_file(s.dir / "err.txt") == "oops\n");
    const process::Outcome three = shell("exit 3", s);
    CHECK_FALSE(three.exited_ok());
    CHECK_FALSE(three.signaled);
    CHECK(three.code == 3);
    const process::Outcome killed = shell("kill -SEGV $$", s);
    CHECK(killed.signaled);
    CHECK(killed.code == 11);
    CHECK_FALSE(killed.timed_out);
    CHECK(process::signal_name(11).rfind("signal 11 (", 0) == 0);
}

TEST_CASE("subprocess: at the deadline the whole process group is killed") {
    Scratch s;
    // A background grandchild that would outlive its shell if only the shell were killed.
    const std::string marker = (s.dir / "survived").string();
    const auto started = std::chrono::steady_clock::now();
    const process::Outcome r =
        shell("(sleep 2; touch " + process::shell_quote(marker) + ") & sleep 30", s, 0.3);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    CHECK(r.timed_out);
    CHECK(r.signaled);
    CHECK(wall < 10);
    // The grandchild was in the group: it never gets to write its marker.
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    CHECK_FALSE(fs::exists(marker));
}

TEST_CASE("subprocess: one file for both streams, a working directory, PATH lookup") {
    Scratch s;
    fs::create_directories(s.dir / "work");
    process::Command c;
    c.argv = {"sh", "-c", "echo one; echo two >&2; pwd"};
    c.search_path = true;
    c.stdout_file = c.stderr_file = s.dir / "both.txt";
    c.working_dir = s.dir / "work";
    const process::Outcome r = process::run(c);
    CHECK(r.exited_ok());
    CHECK(read_small_file(s.dir / "both.txt") ==
          "one\ntwo\n" + fs::canonical(s.dir / "work").string() + "\n");
    CHECK(r.peak_memory_bytes > 0);
}

TEST_CASE("subprocess: a program that cannot be run exits 127 and says why") {
    Scratch s;
    process::Command c;
    c.argv = {(s.dir / "no-such-program").string(), "x"};
    c.stderr_file = s.dir / "err.txt";
    const process::Outcome r = process::run(c);
    CHECK_FALSE(r.signaled);
    CHECK(r.code == 127);
    CHECK(read_small_file(s.dir / "err.txt").find("cannot run " + c.argv[0]) != std::string::npos);
    c.argv = {"no-such-program-on-the-path-hocbs"};
    c.search_path = true;
    CHECK(process::run(c).code == 127);
    CHECK_THROWS_AS(process::run(process::Command{}), std::invalid_argument);
}

TEST_CASE("subprocess: shell_quote survives /bin/sh") {
    Scratch s;
    for (const std::string word :
         {"plain/path-1.map", "it's here", "", "a b\tc", "$HOME `x` \"q\" \\ *?"}) {
        INFO(word);
        const process::Outcome r = shell("printf %s " + process::shell_quote(word), s);
        CHECK(r.exited_ok());
        CHECK(read_small_file(s.dir / "out.txt") == word);
    }
    CHECK(process::shell_quote("plain/path-1.map") == "plain/path-1.map");
}
