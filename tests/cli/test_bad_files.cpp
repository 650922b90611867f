// Bad files, run as a user runs the demos (issue 12): goldens, tolerance tables, batch files and
// shaders that are FIFOs or devices, PNGs that declare absurd sizes, outputs that would overwrite
// an input or go through a dangling link, a loop or into a read-only folder, names that are not
// .png, stdout that cannot be written. Each ends with one line on stderr and exit 2 (usage) or 1
// (runtime), without a hang, and no input is overwritten.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/image.h"
#include "process.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

const std::string bin_dir = CGLAB_BIN_DIR;
const std::string golden_dir = CGLAB_GOLDEN_DIR;
const std::string scratch = CGLAB_SCRATCH_DIR;
const std::string golden = golden_dir + "/stencil_mask/color_with_stencil.png";
const std::vector<std::string> golden_render = {"--headless", "--size", "256x256", "--variant", "color_with_stencil"};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// A fresh, empty folder in the scratch area.
std::string fresh_folder(const std::string& name) {
  const std::string folder = scratch + "/bad-files-" + name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

ProcessResult run_stencil_mask(std::vector<std::string> args, const std::vector<std::string>& env = {}) {
  args.insert(args.begin(), bin_dir + "/stencil_mask");
  return run_process(args, env);
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void expect_one_line_failure(const ProcessResult& r, int code, const std::string& what) {
  EXPECT_EQ(r.exit_code, code) << what << "\nstderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": not one line on stderr: " << r.err;
}

// A PNG of 58 bytes: signature, an IHDR declaring width x height 8-bit RGB, one byte of IDAT, IEND.
std::string png_header_only(uint32_t width, uint32_t height) {
  const auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size());
    return be32(data.size()) + body + be32(crc);
  };
  const std::string ihdr = be32(width) + be32(height) + std::string{8, 2, 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", "x") + chunk("IEND", "");
}

TEST(BadInputFiles, FifosAndDevicesAreRefusedWithoutWaiting) {
  const std::string folder = fresh_folder("fifos");
  const std::string fifo = folder + "/golden.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {fifo, std::string("/dev/zero")}) {
    const ProcessResult r = run_stencil_mask(plus(golden_render, {"--compare", path}));
    expect_one_line_failure(r, 1, "--compare " + path);
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  }
  // golden/<demo>/<variant>.png finds its tolerance table two folders up.
  fs::create_directories(folder + "/golden/stencil_mask");
  fs::copy_file(golden, folder + "/golden/stencil_mask/color_with_stencil.png");
  ASSERT_EQ(mkfifo((folder + "/golden/tolerances.json").c_str(), 0600), 0);
  const ProcessResult table =
      run_stencil_mask(plus(golden_render, {"--compare", folder + "/golden/stencil_mask/color_with_stencil.png"}));
  expect_one_line_failure(table, 1, "tolerances.json as a FIFO");
  EXPECT_NE(table.err.find("tolerances.json: not a regular file"), std::string::npos) << table.err;
  // Every shader as a FIFO, then as a link to /dev/zero: phong_vs_blinn always shades per pixel.
  for (const bool device : {false, true}) {
    const std::string shaders = fresh_folder(device ? "shaders-zero" : "shaders-fifo");
    for (const auto& entry : fs::directory_iterator(std::string(CGLAB_SOURCE_DIR) + "/shaders")) {
      const std::string path = shaders + "/" + entry.path().filename().string();
      if (device) {
        fs::create_symlink("/dev/zero", path);
      } else {
        ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
      }
    }
    const ProcessResult r =
        run_process({bin_dir + "/phong_vs_blinn", "--headless", "--size", "16x16"}, {"CGLAB_SHADER_DIR=" + shaders});
    expect_one_line_failure(r, 1, device ? "shaders linked to /dev/zero" : "shaders as FIFOs");
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  }
}

// The font of the pictures' text (light_sources labels its light) as a FIFO and as a device.
TEST(BadInputFiles, AFontThatIsNoRegularFileIsRefusedWithoutWaiting) {
  const std::string fifo = fresh_folder("font-fifo") + "/font.ttf";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& font : {fifo, std::string("/dev/zero")}) {
    const ProcessResult r =
        run_process({bin_dir + "/light_sources", "--headless", "--size", "64x64"}, {"CGLAB_FONT=" + font});
    expect_one_line_failure(r, 1, "CGLAB_FONT=" + font);
    EXPECT_NE(r.err.find("text: cannot read " + font + ": not a regular file"), std::string::npos) << r.err;
  }
}

TEST(BadInputFiles, APngDeclaringAHugeSizeIsRefusedAfterItsHeader) {
  const std::string folder = fresh_folder("huge-png");
  for (const uint32_t side : {20000u, 100000u}) {
    const std::string path = folder + "/declares-" + std::to_string(side) + ".png";
    std::ofstream(path, std::ios::binary) << png_header_only(side, side);
    const ProcessResult r = run_stencil_mask(plus(golden_render, {"--compare", path}));
    expect_one_line_failure(r, 1, path);
    EXPECT_NE(r.err.find(path), std::string::npos) << "names the file: " << r.err;
    EXPECT_NE(r.err.find("more than 8192 pixels on a side"), std::string::npos) << r.err;
  }
}

// --out, --compare and --diff naming one file, directly, through a link, a hard link or "..":
// a usage error before anything is written, and the golden keeps its bytes.
TEST(BadOutputFiles, TwoOptionsNamingTheSameFileAreAUsageError) {
  const std::string folder = fresh_folder("same");
  const std::string g = folder + "/g.png", link = folder + "/link.png", hard = folder + "/hard.png";
  fs::copy_file(golden, g);
  fs::create_symlink(g, link);
  fs::create_hard_link(g, hard);
  fs::create_directories(folder + "/sub");
  const std::string before = read_bytes(g);
  const std::vector<std::vector<std::string>> cases = {
      {"--out", g, "--compare", g},
      {"--compare", g, "--diff", g},
      {"--out", folder + "/d.png", "--compare", g, "--diff", folder + "/d.png"},
      {"--out", link, "--compare", g},
      {"--out", hard, "--compare", g},
      {"--out", folder + "/sub/../g.png", "--compare", g},
      {"--compare", g, "--diff", folder + "/./g.png"}};
  for (const auto& args : cases) {
    const ProcessResult r = run_stencil_mask(plus(golden_render, plus(args, {"--set", "func=notequal"})));
    expect_one_line_failure(r, 2, args[1] + " " + args[3]);
    EXPECT_NE(r.err.find("are the same file"), std::string::npos) << r.err;
    EXPECT_EQ(read_bytes(g), before) << "the golden was overwritten";
    EXPECT_FALSE(fs::exists(folder + "/d.png"));
  }
  const std::string batch = folder + "/lines.batch";
  std::ofstream(batch) << R"({"variant": "color_with_stencil", "size": "256x256", "out": ")" << g
                       << R"(", "compare": ")" << g << "\"}\n";
  const ProcessResult r = run_stencil_mask({"--headless", "--batch", batch});
  expect_one_line_failure(r, 2, "a batch line with out = compare");
  EXPECT_EQ(read_bytes(g), before);
}

TEST(BadOutputFiles, OnlyPngNamesAreWritten) {
  const std::string folder = fresh_folder("names");
  for (const std::string& name : std::vector<std::string>{"x.jpg", "x.png.txt", "png", "x"}) {
    expect_one_line_failure(run_stencil_mask({"--headless", "--size", "8x8", "--out", folder + "/" + name}), 2, name);
    expect_one_line_failure(run_stencil_mask(plus(golden_render, {"--compare", golden, "--diff", folder + "/" + name})),
                            2, name);
  }
  EXPECT_TRUE(fs::is_empty(folder));
  // Upper case counts, and a name of 250 characters (255 is the usual limit) is written as given.
  const std::string upper = folder + "/X.PNG", long_name = folder + "/" + std::string(246, 'a') + ".png";
  for (const std::string& path : {upper, long_name}) {
    const ProcessResult r = run_stencil_mask({"--headless", "--size", "8x8", "--out", path});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_png(path).width, 8);
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator{}), 2) << "a temporary was left";
}

// A dangling link or a loop at --out is refused before rendering, not replaced by a file; a link
// into a folder the user cannot write fails as early as the direct path does (exit 2).
TEST(BadOutputFiles, LinksThatLeadNowhereWritableAreUsageErrors) {
  const std::string folder = fresh_folder("links");
  const std::string dangling = folder + "/dangling.png", loop_a = folder + "/a.png", loop_b = folder + "/b.png";
  fs::create_symlink(folder + "/missing.png", dangling);
  fs::create_symlink(loop_b, loop_a);
  fs::create_symlink(loop_a, loop_b);
  for (const std::string& path : {dangling, loop_a}) {
    const ProcessResult r = run_stencil_mask({"--headless", "--size", "8x8", "--out", path});
    expect_one_line_failure(r, 2, path);
    EXPECT_TRUE(fs::is_symlink(path)) << path << " was replaced";
  }
  EXPECT_FALSE(fs::exists(folder + "/missing.png"));

  // As root every folder is writable: the demo runs as nobody, the link lies in a folder nobody may
  // write to, and it points into one nobody may not.
  const bool root = geteuid() == 0;
  char shared_template[] = "/tmp/cglab-links-XXXXXX";
  ASSERT_NE(mkdtemp(shared_template), nullptr);
  const std::string shared = shared_template;
  ASSERT_EQ(chmod(shared.c_str(), 0777), 0);
  const std::string locked = fresh_folder("locked");
  const std::string target = locked + "/target.png";
  std::ofstream(target) << "old";
  ASSERT_EQ(chmod(locked.c_str(), 0555), 0);
  const std::string link = shared + "/into-locked.png";
  fs::create_symlink(target, link);
  std::vector<std::string> argv = {bin_dir + "/stencil_mask", "--headless", "--size", "8x8", "--out"};
  if (root) argv.insert(argv.begin(), {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"});
  for (const std::string& path : {link, target}) {
    const ProcessResult r = run_process(plus(argv, {path}));
    expect_one_line_failure(r, 2, "--out " + path);
    EXPECT_NE(r.err.find("is not writable"), std::string::npos) << r.err;
  }
  EXPECT_EQ(read_bytes(target), "old");
  fs::remove_all(shared);
  chmod(locked.c_str(), 0755);
}

// What cannot be written to stdout is a failure: exit 1 and one line, never exit 0.
TEST(StdoutWriteErrors, AFullDiskOrAClosedStdoutIsARuntimeError) {
  const std::string demo = bin_dir + "/stencil_mask";
  for (const std::string& command :
       {demo + " --headless --size 8x8 --json > /dev/full", demo + " --list-variants > /dev/full",
        demo + " --list-variants >&-", demo + " --help >&-"}) {
    const ProcessResult r = run_process({"sh", "-c", command});
    expect_one_line_failure(r, 1, command);
    EXPECT_NE(r.err.find("cannot write to stdout"), std::string::npos) << command << ": " << r.err;
  }
  // With stdout closed the PNG must not take its place: the JSON never lands in the file.
  const std::string out = fresh_folder("stdout") + "/frame.png";
  const ProcessResult r = run_process({"sh", "-c", demo + " --headless --size 8x8 --json --out " + out + " >&-"});
  expect_one_line_failure(r, 1, "--json --out with stdout closed");
  EXPECT_EQ(read_png(out).width, 8);
}

}  // namespace
}  // namespace cglab
