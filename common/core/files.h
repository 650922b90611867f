// The files a run is given and the files it writes, each through one helper, so that a bad path
// ends with one clear line: an input is a regular file under a size cap (a FIFO or a device would
// block or never end); an output is written atomically through an exclusive temporary in the
// target's folder that nobody can plant a link at, and no half-written file is left behind.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace cglab {

// The whole of `path`. Throws RuntimeError("cannot read PATH: reason") when it cannot be opened,
// is not a regular file (a FIFO, a device, a folder) or is larger than `max_bytes`. Never blocks
// on a FIFO.
std::string read_input_file(const std::string& path, std::size_t max_bytes);

// Throws UsageError("OPTION PATH: reason") when an output cannot go to `path`: empty, a dangling
// link or a link loop, something other than a regular file (or a link to one), a folder that is
// missing or not writable (the folder of the file a link names).
void check_output_file(const std::string& path, const std::string& option);

// Writes `bytes` to `path` (a link there is followed: the file it names is replaced and keeps its
// permissions). The data goes to an unnamed file (O_TMPFILE; on file systems without it an
// exclusive mkstemp name) in the target's folder that is renamed over the target only once it is
// complete. SIGTERM, SIGINT and SIGHUP during the write remove the temporary and print one line;
// a file-size limit (SIGXFSZ) is an ordinary write error. Throws RuntimeError with the reason.
void write_file_atomic(const std::string& path, const std::string& bytes);

// Throws UsageError when two of the named paths ({"--out", path}, ...; empty ones are skipped)
// are the same file: the same device and inode where both exist, else the same path once links
// and "." / ".." are resolved.
void check_distinct_files(const std::vector<std::pair<std::string, std::string>>& named_paths);

}  // namespace cglab
