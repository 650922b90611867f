#include "core/files.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/errors.h"

namespace cglab {

namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

// The file an output to `path` replaces or creates: `path`, or the file a link there names.
// Empty, with the reason in *problem, when nothing may be written there.
std::string output_target(const std::string& path, std::string* problem) {
  if (path.empty()) {
    *problem = "empty path";
    return "";
  }
  std::string target = path;
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) {  // e.g. a name longer than the file system takes
      *problem = std::strerror(errno);
      return "";
    }
  } else if (S_ISLNK(st.st_mode)) {
    char resolved[PATH_MAX];
    if (stat(path.c_str(), &st) != 0) {
      *problem = errno == ELOOP    ? "a link loop"
                 : errno == ENOENT ? "a dangling link (the file it names does not exist)"
                                   : std::strerror(errno);
      return "";
    }
    if (!S_ISREG(st.st_mode)) {
      *problem = "a link to something other than a regular file";
      return "";
    }
    if (!realpath(path.c_str(), resolved)) {
      *problem = std::strerror(errno);
      return "";
    }
    target = resolved;
  } else if (!S_ISREG(st.st_mode)) {
    *problem = "not a regular file";
    return "";
  }
  const std::string folder = folder_of(target);
  if (access(folder.c_str(), W_OK | X_OK) != 0) {
    *problem = "folder " + folder + " is not writable (" + std::strerror(errno) + ")";
    return "";
  }
  return target;
}

// What a signal during a write removes and says; filled before the handlers are installed, read
// only by the handler (async-signal-safe: unlink, write, signal, raise).
char pending_temp[PATH_MAX + 32];
volatile sig_atomic_t pending_temp_named = 0;
char pending_message[PATH_MAX + 128];
size_t pending_message_length = 0;

const char* signal_name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    default: return "SIGHUP";
  }
}

extern "C" void remove_temporary_and_die(int signal) {
  if (pending_temp_named) unlink(pending_temp);
  const char* name = signal_name(signal);
  const char* tail = " (no partial file left)\n";
  // One line: "<program>: error: cannot write <path>: stopped by SIGTERM (no partial file left)".
  ssize_t ignored = write(STDERR_FILENO, pending_message, pending_message_length);
  ignored = write(STDERR_FILENO, name, std::strlen(name));
  ignored = write(STDERR_FILENO, tail, std::strlen(tail));
  (void)ignored;
  ::signal(signal, SIG_DFL);
  raise(signal);  // the parent still sees the signal as the cause
}

// While it lives, the signals that end a program remove the temporary first, and a file-size
// limit makes write() fail with EFBIG instead of killing the process without a word.
class WriteGuard {
 public:
  explicit WriteGuard(const std::string& path) {
    std::string message =
        std::string(program_invocation_short_name) + ": error: cannot write " + path + ": stopped by ";
    message.resize(std::min(message.size(), sizeof pending_message));
    std::memcpy(pending_message, message.data(), message.size());
    pending_message_length = message.size();
    pending_temp_named = 0;
    struct sigaction action {};
    action.sa_handler = remove_temporary_and_die;
    sigfillset(&action.sa_mask);
    for (size_t i = 0; i < std::size(kSignals); ++i) {
      sigaction(kSignals[i], nullptr, &saved_[i]);
      if (saved_[i].sa_handler != SIG_IGN) sigaction(kSignals[i], &action, nullptr);  // nohup stays nohup
    }
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGXFSZ, &ignore, &saved_xfsz_);
  }
  WriteGuard(const WriteGuard&) = delete;
  WriteGuard& operator=(const WriteGuard&) = delete;
  ~WriteGuard() {
    for (size_t i = 0; i < std::size(kSignals); ++i) sigaction(kSignals[i], &saved_[i], nullptr);
    sigaction(SIGXFSZ, &saved_xfsz_, nullptr);
    pending_temp_named = 0;
  }

  // The temporary now has this name: a signal removes it.
  void named(const std::string& temp) {
    pending_temp_named = 0;
    std::snprintf(pending_temp, sizeof pending_temp, "%s", temp.c_str());
    pending_temp_named = 1;
  }
  void unnamed() { pending_temp_named = 0; }

 private:
  static constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};
  struct sigaction saved_[std::size(kSignals)]{};
  struct sigaction saved_xfsz_ {};
};

std::string write_all(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::strerror(errno);
    done += n;
  }
  return "";
}

// A name in `folder` that does not exist now: ".cglab-" and 12 random hex digits.
std::string random_name(const std::string& folder) {
  unsigned char random[6] = {};
  if (getrandom(random, sizeof random, 0) != sizeof random) {
    for (size_t i = 0; i < sizeof random; ++i) random[i] = static_cast<unsigned char>(getpid() >> (8 * (i % 4)));
  }
  char name[32];
  std::snprintf(name, sizeof name, ".cglab-%02x%02x%02x%02x%02x%02x", random[0], random[1], random[2], random[3],
                random[4], random[5]);
  return folder + "/" + name;
}

// Gives the unnamed file `fd` a fresh name in `folder`; empty when it failed, with *error set.
std::string link_unnamed(int fd, const std::string& folder, WriteGuard& guard, std::string* error) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string temp = random_name(folder);
    guard.named(temp);
    if (linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) == 0) return temp;
    guard.unnamed();
    if (errno != EEXIST) break;
  }
  *error = std::strerror(errno);
  return "";
}

// Follows the links at the last component (also dangling ones), then resolves the folder.
std::string resolved_path(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
    char link[PATH_MAX];
    const ssize_t n = readlink(p.c_str(), link, sizeof link);
    if (n <= 0) break;
    const std::string next(link, n);
    p = next[0] == '/' ? next : folder_of(p) + "/" + next;
  }
  char folder[PATH_MAX];
  if (realpath(folder_of(p).c_str(), folder)) return std::string(folder) + "/" + name_of(p);
  return std::filesystem::absolute(p).lexically_normal().string();
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  return resolved_path(a) == resolved_path(b);
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw RuntimeError("cannot read " + path + ": " + std::strerror(errno));
  struct stat st {};
  std::string text, problem;
  if (fstat(fd, &st) != 0) {
    problem = std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    problem = "a folder, not a file";
  } else if (!S_ISREG(st.st_mode)) {
    problem = "not a regular file (a FIFO, socket or device)";
  } else if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    problem = max_bytes % (1 << 20) == 0 ? "larger than " + std::to_string(max_bytes >> 20) + " MiB"
                                         : "larger than " + std::to_string(max_bytes) + " bytes";
  } else {
    text.resize(st.st_size);
    size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = read(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        problem = n < 0 ? std::strerror(errno) : "shorter than its size (changed while read)";
        break;
      }
      done += n;
    }
  }
  close(fd);
  if (!problem.empty()) throw RuntimeError("cannot read " + path + ": " + problem);
  return text;
}

void check_output_file(const std::string& path, const std::string& option) {
  std::string problem;
  if (output_target(path, &problem).empty()) throw UsageError(option + " " + path + ": " + problem);
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  std::string error;
  const std::string target = output_target(path, &error);
  if (target.empty()) throw RuntimeError("cannot write " + path + ": " + error);
  struct stat old {};
  const bool exists = stat(target.c_str(), &old) == 0;
  const std::string folder = folder_of(target);

  WriteGuard guard(path);
  std::string temp;  // the temporary's name once it has one
  int fd = open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  const bool unnamed = fd >= 0;
  if (!unnamed) {
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
      throw RuntimeError("cannot write " + path + ": " + std::strerror(errno));
    }
    // No O_TMPFILE here: mkstemp makes an exclusive new name (O_EXCL never follows a link).
    std::string pattern = folder + "/.cglab-XXXXXX";
    fd = mkostemp(pattern.data(), O_CLOEXEC);
    if (fd < 0) throw RuntimeError("cannot write " + path + ": " + std::strerror(errno));
    temp = pattern;
    guard.named(temp);
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);  // as a new file made with open() gets
  }
  if (exists) fchmod(fd, old.st_mode & 07777);
  error = write_all(fd, bytes);
  if (error.empty() && unnamed) temp = link_unnamed(fd, folder, guard, &error);
  if (close(fd) != 0 && error.empty()) error = std::strerror(errno);
  if (error.empty() && std::rename(temp.c_str(), target.c_str()) != 0) error = std::strerror(errno);
  if (!error.empty()) {
    if (!temp.empty()) unlink(temp.c_str());
    throw RuntimeError("cannot write " + path + ": " + error);
  }
}

void check_distinct_files(const std::vector<std::pair<std::string, std::string>>& named_paths) {
  for (size_t i = 0; i < named_paths.size(); ++i) {
    for (size_t j = i + 1; j < named_paths.size(); ++j) {
      const auto& [option_a, a] = named_paths[i];
      const auto& [option_b, b] = named_paths[j];
      if (a.empty() || b.empty() || !same_file(a, b)) continue;
      throw UsageError(option_a + " " + a + " and " + option_b + " " + b + " are the same file");
    }
  }
}

}  // namespace cglab
