// color_models --convert, run as a user runs it: the slide's example, every model in, exactly the
// four lines on stdout and nothing on stderr; every bad value one line on stderr, exit 2, nothing
// on stdout.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "process.h"

namespace cglab {
namespace {

ProcessResult convert(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {std::string(CGLAB_BIN_DIR) + "/color_models"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(text.substr(start, end - start));
  }
  if (start < text.size()) lines.push_back(text.substr(start) + "<no newline>");
  return lines;
}

TEST(ColorConvert, TheSlidesExample) {
  const ProcessResult r = convert({"--convert", "hsv=60,1,0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 4u) << r.out;
  EXPECT_EQ(lines[0], "rgb=128,128,0");
  EXPECT_EQ(lines[1], "cmyk=0,0,1,0.5");
  EXPECT_EQ(lines[2], "hsv=60,1,0.5");
  EXPECT_EQ(lines[3].rfind("lab=", 0), 0u) << lines[3];
}

TEST(ColorConvert, EveryModelGivesFourLinesInOrder) {
  for (const char* value : {"rgb=255,0,0", "cmyk=0,1,1,0", "hsv=0,1,1", "lab=53.24,80.09,67.22", "rgb=127.5,127.5,0",
                            "hsv=360,0.5,0.25", "cmyk=0.2,0.4,0.6,1", "lab=0,0,0", "rgb=0,0,0"}) {
    const ProcessResult r = convert({"--convert", value});
    ASSERT_EQ(r.exit_code, 0) << value << ": " << r.err;
    EXPECT_EQ(r.err, "") << value;
    const std::vector<std::string> lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), 4u) << value << ": " << r.out;
    const char* prefixes[4] = {"rgb=", "cmyk=", "hsv=", "lab="};
    for (int i = 0; i < 4; ++i) EXPECT_EQ(lines[i].rfind(prefixes[i], 0), 0u) << value << ": " << lines[i];
  }
  EXPECT_EQ(lines_of(convert({"--convert", "cmyk=0,1,1,0"}).out)[0], "rgb=255,0,0");
  EXPECT_EQ(lines_of(convert({"--convert", "lab=53.24,80.09,67.22"}).out)[0], "rgb=255,0,0");
  EXPECT_EQ(lines_of(convert({"--convert", "rgb=127.5,127.5,0"}).out)[0], "rgb=128,128,0");
  EXPECT_EQ(convert({"--convert", "cmyk=0.2,0.4,0.6,1"}).out, "rgb=0,0,0\ncmyk=0,0,0,1\nhsv=0,0,0\nlab=0,0,0\n");
}

TEST(ColorConvert, BadValuesAreOneLineAndExit2) {
  const std::vector<std::vector<std::string>> bad = {{"--convert", "rgb=256,0,0"},
                                                     {"--convert", "rgb=-1,0,0"},
                                                     {"--convert", "hsv=361,1,1"},
                                                     {"--convert", "hsv=60,1.5,0.5"},
                                                     {"--convert", "cmyk=0,0,0,2"},
                                                     {"--convert", "lab=120,0,0"},
                                                     {"--convert", "lab=50,120,0"},
                                                     {"--convert", "hsv=nan,1,1"},
                                                     {"--convert", "rgb=nan,0,0"},
                                                     {"--convert", "cmyk=inf,0,0,0"},
                                                     {"--convert", "rgb=1,2"},
                                                     {"--convert", "rgb=1,2,3,4"},
                                                     {"--convert", "cmyk=0,0,0"},
                                                     {"--convert", "hsv=60,1,"},
                                                     {"--convert", "xyz=1,2,3"},
                                                     {"--convert", "HSV=60,1,0.5"},
                                                     {"--convert", "60,1,0.5"},
                                                     {"--convert", ""},
                                                     {"--convert", "hsv=60,1,0.5", "--headless"},
                                                     {"--convert"}};
  for (const auto& args : bad) {
    std::string what;
    for (const auto& a : args) what += a + " ";
    const ProcessResult r = convert(args);
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": " << r.err;
    EXPECT_EQ(r.out, "") << what;
  }
}

TEST(ColorConvert, HelpNamesTheCommand) {
  const ProcessResult r = convert({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--convert"), std::string::npos);
}

}  // namespace
}  // namespace cglab
