// Output files: the input guard and atomic writes (files.hpp).
#include "io/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io/input_error.hpp"

namespace hocbs {

namespace {

bool identity(const std::string& path, struct stat& st) {
    return !path.empty() && ::stat(path.c_str(), &st) == 0;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
    struct stat sa {
    }, sb{};
    return identity(a, sa) && identity(b, sb) && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void refuse_to_overwrite_inputs(const std::vector<std::string>& outputs,
                                const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const std::string& out = outputs[i];
        if (out.empty()) continue;
        struct stat so {};
        if (!identity(out, so)) {
            // Not there yet: two outputs may still name one new file.
            std::error_code ec;
            const fs::path mine = fs::weakly_canonical(out, ec);
            for (std::size_t j = 0; j < i && !ec; ++j)
                if (!outputs[j].empty() && fs::weakly_canonical(outputs[j], ec) == mine && !ec)
                    throw InputError(out, 0,
                                     "refusing to write two outputs to one file (" + outputs[j] +
                                         " and " + out + ")");
            continue;
        }
        if (S_ISDIR(so.st_mode)) throw InputError(out, 0, "is a directory, not a file");
        // A terminal or /dev/null given twice is no loss.
        if (S_ISCHR(so.st_mode)) continue;
        for (const std::string& in : inputs)
            if (same_file(out, in))
                throw InputError(
                    out, 0,
                    "refusing to overwrite the input file " + in + " (choose another name)");
        for (std::size_t j = 0; j < i; ++j)
            if (same_file(out, outputs[j]))
                throw InputError(out, 0,
                                 "refusing to write two outputs to one file (" + outputs[j] +
                                     " and " + out + ")");
    }
}

void write_file_atomically(const std::string& given, std::string_view text) {
    write_file_atomically(given,
                          [&](const std::function<void(std::string_view)>& sink) { sink(text); });
}

void write_file_atomically(const std::string& given, const ChunkWriter& produce) {
    namespace fs = std::filesystem;
    // A symbolic link keeps pointing where it did: its target is written (replaced).
    std::string path = given;
    struct stat link {};
    if (::lstat(given.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
        std::error_code ec;
        const fs::path target = fs::canonical(given, ec);
        if (!ec) path = target.string();
    }
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a directory, not a file");
    auto write_all = [&](int fd, const std::string& name) {
        produce([&](std::string_view text) {
            std::size_t done = 0;
            while (done < text.size()) {
                const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0) {
                    const std::string why = std::strerror(errno);
                    ::close(fd);
                    throw InputError(name, 0, "cannot write file: " + why);
                }
                done += static_cast<std::size_t>(n);
            }
        });
    };
    if (exists && !S_ISREG(st.st_mode)) {  // a device, FIFO or socket: in place
        const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0)
            throw InputError(path, 0, std::string("cannot write file: ") + std::strerror(errno));
        write_all(fd, path);
        ::close(fd);
        return;
    }
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
    }
    std::string tmp = (parent.empty() ? std::string(".") : parent.string()) + "/." +
                      fs::path(path).filename().string() + ".tmp-XXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0)
        throw InputError(path, 0, std::string("cannot write file: ") + std::strerror(errno));
    try {
        write_all(fd, path);
        // Keep an existing file's permissions (mkstemp makes 0600).
        ::fchmod(fd, exists ? (st.st_mode & 07777) : (0666 & ~[] {
                     const mode_t m = ::umask(0);
                     ::umask(m);
                     return m;
                 }()));
        if (::close(fd) != 0)
            throw InputError(path, 0, std::string("cannot write file: ") + std::strerror(errno));
    } catch (...) {
        ::unlink(tmp.c_str());
        throw;
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmp.c_str());
        throw InputError(path, 0, "cannot write file: " + why);
    }
}

}  // namespace hocbs
