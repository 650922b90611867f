// core/files.h: the atomic writer leaves nothing behind and follows no planted link, whatever
// happens during the write (a file-size limit, SIGTERM, SIGKILL); read_input_file refuses what is
// not a regular file or is too large.
#include "core/files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/errors.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

std::string fresh_folder(const std::string& name) {
  const std::string folder =
      fs::temp_directory_path().string() + "/cglab-files-" + name + "-" + std::to_string(getpid());
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::vector<std::string> names_in(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(WriteFileAtomic, ALinkPlantedWhereTheOldTemporaryWentIsNotFollowed) {
  const std::string folder = fresh_folder("planted");
  const std::string victim = folder + "/victim", out = folder + "/out.png";
  std::ofstream(victim) << "precious";
  // The old writer's temporary was "<target>.tmp.<pid>": a link there made it write the victim.
  fs::create_symlink(victim, out + ".tmp." + std::to_string(getpid()));
  write_file_atomic(out, "new bytes");
  EXPECT_EQ(read_bytes(victim), "precious");
  EXPECT_EQ(read_bytes(out), "new bytes");
  EXPECT_EQ(names_in(folder),
            (std::vector<std::string>{"out.png", "out.png.tmp." + std::to_string(getpid()), "victim"}));
  fs::remove_all(folder);
}

TEST(WriteFileAtomic, ReplacesTheFileALinkNamesAndKeepsItsMode) {
  const std::string folder = fresh_folder("link");
  const std::string target = folder + "/target.png", link = folder + "/link.png";
  std::ofstream(target) << "old";
  ASSERT_EQ(chmod(target.c_str(), 0640), 0);
  fs::create_symlink(target, link);
  write_file_atomic(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_bytes(target), "new");
  struct stat st {};
  ASSERT_EQ(stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(names_in(folder), (std::vector<std::string>{"link.png", "target.png"}));
  fs::remove_all(folder);
}

// In a child: a file-size limit of 1000 bytes. Without the writer's guard SIGXFSZ would kill the
// process without a word; with it the write fails with EFBIG and the temporary goes.
TEST(WriteFileAtomic, AFileSizeLimitIsAWriteErrorAndLeavesNothing) {
  const std::string folder = fresh_folder("fsize");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit limit{1000, 1000};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomic(folder + "/out.png", std::string(100000, 'x'));
    } catch (const RuntimeError& e) {
      _exit(std::string(e.what()).find("File too large") != std::string::npos ? 0 : 3);
    }
    _exit(4);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(names_in(folder).empty());
  fs::remove_all(folder);
}

bool supports_o_tmpfile(const std::string& folder) {
  const int fd = open(folder.c_str(), O_TMPFILE | O_WRONLY, 0600);
  if (fd < 0) return false;
  close(fd);
  return true;
}

// A child writes 32 MiB again and again; once its temporary is open (seen in /proc/<pid>/fd),
// the signal comes. Returns the child's stderr.
std::string kill_during_write(const std::string& folder, int signal, int* status) {
  const std::string err = folder + ".stderr";
  const pid_t child = fork();
  if (child == 0) {
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(fd, STDERR_FILENO);
    const std::string bytes(32 << 20, 'x');
    for (;;) write_file_atomic(folder + "/out.png", bytes);
  }
  const std::string fds = "/proc/" + std::to_string(child) + "/fd";
  for (bool writing = false; !writing;) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(fds, ec)) {
      const std::string where = fs::read_symlink(entry.path(), ec).string();
      if (where.rfind(folder + "/", 0) == 0 && where.find("out.png") == std::string::npos) writing = true;
    }
    if (!writing) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(child, signal);
  waitpid(child, status, 0);
  return read_bytes(err);
}

TEST(WriteFileAtomic, SigtermDuringAWriteRemovesTheTemporaryAndSaysSo) {
  const std::string folder = fresh_folder("sigterm");
  int status = 0;
  const std::string err = kill_during_write(folder, SIGTERM, &status);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM) << "the signal stays the cause of death";
  for (const std::string& name : names_in(folder)) EXPECT_EQ(name, "out.png") << "left behind";
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("cannot write " + folder + "/out.png: stopped by SIGTERM"), std::string::npos) << err;
  fs::remove_all(folder);
  fs::remove(folder + ".stderr");
}

// SIGKILL cannot be caught: the data goes to an unnamed file (O_TMPFILE) that vanishes with it.
TEST(WriteFileAtomic, SigkillDuringAWriteLeavesNothing) {
  const std::string folder = fresh_folder("sigkill");
  if (!supports_o_tmpfile(folder)) GTEST_SKIP() << folder << "'s file system has no O_TMPFILE";
  for (int round = 0; round < 3; ++round) {
    int status = 0;
    kill_during_write(folder, SIGKILL, &status);
    ASSERT_TRUE(WIFSIGNALED(status));
    for (const std::string& name : names_in(folder)) EXPECT_EQ(name, "out.png") << "left behind";
  }
  fs::remove_all(folder);
  fs::remove(folder + ".stderr");
}

TEST(ReadInputFile, RefusesWhatIsNotARegularFileOrTooLarge) {
  const std::string folder = fresh_folder("inputs");
  const std::string fifo = folder + "/fifo", big = folder + "/big";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::ofstream(big) << std::string(2000, 'x');
  EXPECT_EQ(read_input_file(big, 2000).size(), 2000u);
  for (const std::string& path : {fifo, std::string("/dev/zero"), folder}) {
    EXPECT_THROW(read_input_file(path, 1 << 20), RuntimeError) << path;
  }
  try {
    read_input_file(big, 1999);
    ADD_FAILURE() << "a file over the cap was read";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read " + big + ": larger than"), std::string::npos) << e.what();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace cglab
