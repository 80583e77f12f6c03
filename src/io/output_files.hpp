// What every subcommand that writes files shares: never overwrite an input (same
// device and inode, so hard and symbolic links count), and write outputs so that an
// interrupted run leaves either the old file or the complete new one.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hocbs {

// Throws InputError(output, 0, "refusing to overwrite the input file X (choose another
// name)") when one of `outputs` is the same file as one of `inputs`, or when two
// outputs are the same file (one would overwrite the other), and InputError(output, 0,
// "is a directory, not a file") for an output that is a folder. Paths that do not exist
// are never the same as an existing input; empty strings are skipped. Call it before
// any work starts.
void refuse_to_overwrite_inputs(const std::vector<std::string>& outputs,
                                const std::vector<std::string>& inputs);

// Whether a and b name the same existing file (stat: device and inode).
bool same_file(const std::string& a, const std::string& b);

// Writes `text` to `path`: a regular file (or a new one) is written to a temporary
// name in the same folder and renamed over it, so it is complete or untouched; a
// character device or FIFO (/dev/stdout, a pipe) is written in place; a symbolic
// link's target is written, the link kept. Creates the parent folders. Throws InputError(path, 0,
// ...) on failure (the temporary file is removed).
void write_file_atomically(const std::string& path, std::string_view text);
// The same, for output produced in pieces (a certificate of many megabytes): `write`
// hands each piece to the sink it is given.
using ChunkWriter = std::function<void(const std::function<void(std::string_view)>& sink)>;
void write_file_atomically(const std::string& path, const ChunkWriter& write);

}  // namespace hocbs
