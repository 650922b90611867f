// Golden tests: every variant of every demo rendered on one backend (each its own process) and
// compared with golden/<demo>/<variant>.png through OpenImageIO, loaded once for the whole run.
// With --wrong-renders, each line of tests/golden/wrong_renders.tsv renders a variant with a changed
// parameter or a missing GL state, and that render must FAIL its golden: proof that every
// comparison can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "suite.h"

namespace cglab::suite {
namespace {

Paths paths;
std::string out_dir;

std::string test_name(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

std::string describe(const Check& c) {
  if (!c.result) return c.problem;
  std::ostringstream s;
  s << c.result->failing_pixels << " px over " << c.result->tolerance.threshold_lsb << " LSB (allowed "
    << c.result->tolerance.max_failing_pixels << "), max " << c.result->max_error_lsb << " LSB, "
    << c.result->differing_pixels << " px differ";
  return s.str();
}

void register_goldens(const std::string& backend) {
  for (const auto& demo : demos(paths)) {
    for (const auto& variant : variants(paths, demo)) {
      testing::RegisterTest(("Golden_" + backend).c_str(), test_name(demo + "__" + variant).c_str(), nullptr, nullptr,
                            __FILE__, __LINE__, [=]() -> testing::Test* {
                              struct T : testing::Test {
                                std::string demo, variant, backend;
                                void TestBody() override {
                                  const std::string png = out_dir + "/" + backend + "/" + demo + "/" + variant + ".png";
                                  render(paths, RenderJob{demo, variant, backend, {}, png});
                                  const Check c = check(paths, demo, variant, png);
                                  EXPECT_TRUE(c.passed())
                                      << demo << "/" << variant << " on " << backend << ": " << describe(c) << " (see "
                                      << png << ", .golden.png, .diff.png)";
                                }
                              };
                              auto* t = new T;
                              t->demo = demo;
                              t->variant = variant;
                              t->backend = backend;
                              return t;
                            });
    }
  }
}

// The default tolerance is as tight as the measurements allow (docs/tolerances.md): a frame off by
// 1 LSB everywhere passes, a single pixel off by 2 LSB fails.
void register_tolerance_checks() {
  testing::RegisterTest(
      "Tolerance", "DefaultAllowsOneLsbAndNoPixelBeyond", nullptr, nullptr, __FILE__, __LINE__, []() -> testing::Test* {
        struct T : testing::Test {
          void TestBody() override {
            const Tolerance t = tolerance_for(paths.golden_dir + "/tolerances.json", "no_such_demo", "no_such_variant");
            Image golden;
            golden.width = golden.height = kGoldenSize;
            golden.rgb.assign(size_t(kGoldenSize) * kGoldenSize * 3, 128);
            Image off_by_one = golden;
            for (auto& c : off_by_one.rgb) c = 129;
            EXPECT_TRUE(compare_images(off_by_one, golden, t).passed);
            Image one_pixel_off = golden;
            one_pixel_off.pixel(17, 200)[1] = 130;
            const CompareResult r = compare_images(one_pixel_off, golden, t);
            EXPECT_FALSE(r.passed);
            EXPECT_EQ(r.failing_pixels, 1);
            EXPECT_EQ(r.max_error_lsb, 2);
          }
        };
        return new T;
      });
}

struct WrongRender {
  std::string demo, variant, why;
  std::vector<std::string> settings;
};

std::vector<WrongRender> read_wrong_renders(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw RuntimeError("cannot read " + file);
  std::vector<WrongRender> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    WrongRender w;
    std::string settings;
    std::getline(fields, w.demo, '\t');
    std::getline(fields, w.variant, '\t');
    std::getline(fields, settings, '\t');
    std::getline(fields, w.why);
    std::istringstream each(settings);
    for (std::string s; each >> s;) w.settings.push_back(s);
    if (w.demo.empty() || w.variant.empty() || w.settings.empty())
      throw RuntimeError("malformed line in " + file + ": " + line);
    cases.push_back(w);
  }
  return cases;
}

void register_wrong_renders(const std::string& file) {
  const auto cases = read_wrong_renders(file);
  const std::string backend = golden_backend(paths);  // asked once, not once per case
  int n = 0;
  for (const auto& w : cases) {
    testing::RegisterTest(
        "WrongRender", test_name(w.demo + "__" + w.variant + "__" + std::to_string(++n)).c_str(), nullptr, nullptr,
        __FILE__, __LINE__, [=]() -> testing::Test* {
          struct T : testing::Test {
            WrongRender w;
            int n;
            std::string backend;
            void TestBody() override {
              const std::string png = out_dir + "/wrong/" + w.demo + "/" + w.variant + "-" + std::to_string(n) + ".png";
              render(paths, RenderJob{w.demo, w.variant, backend, w.settings, png});
              const Check c = check(paths, w.demo, w.variant, png);
              ASSERT_TRUE(c.result) << c.problem;
              EXPECT_FALSE(c.result->passed) << w.demo << "/" << w.variant << " with a wrong render (" << w.why
                                             << ") still matches its golden: " << describe(c);
            }
          };
          auto* t = new T;
          t->w = w;
          t->n = n;
          t->backend = backend;
          return t;
        });
  }
  // Every variant of every demo has at least one wrong render, and every golden file has a variant.
  testing::RegisterTest(
      "WrongRender", "EveryVariantIsCovered", nullptr, nullptr, __FILE__, __LINE__, [=]() -> testing::Test* {
        struct T : testing::Test {
          std::vector<WrongRender> cases;
          void TestBody() override {
            for (const auto& demo : demos(paths)) {
              for (const auto& variant : variants(paths, demo)) {
                const bool covered = std::any_of(cases.begin(), cases.end(), [&](const WrongRender& w) {
                  return w.demo == demo && w.variant == variant;
                });
                EXPECT_TRUE(covered) << demo << "/" << variant << " has no line in tests/golden/wrong_renders.tsv";
              }
            }
          }
        };
        auto* t = new T;
        t->cases = cases;
        return t;
      });
}

}  // namespace
}  // namespace cglab::suite

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  using namespace cglab::suite;
  std::string backend, wrong_renders;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--bin")
      paths.bin_dir = value;
    else if (flag == "--demos")
      paths.demo_list = value;
    else if (flag == "--golden")
      paths.golden_dir = value;
    else if (flag == "--out")
      out_dir = value;
    else if (flag == "--backend")
      backend = value;
    else if (flag == "--wrong-renders")
      wrong_renders = value;
    else {
      std::cerr << "golden_tests: usage: unknown option " << flag << "\n";
      return 2;
    }
  }
  if (paths.bin_dir.empty() || paths.golden_dir.empty() || out_dir.empty() ||
      (backend.empty() == wrong_renders.empty())) {
    std::cerr
        << "golden_tests: usage: --bin DIR --demos FILE --golden DIR --out DIR (--backend B | --wrong-renders FILE)\n";
    return 2;
  }
  try {
    if (demos(paths).empty()) throw cglab::RuntimeError("the demo list " + paths.demo_list + " is empty");
    if (!backend.empty()) register_goldens(backend);
    if (!wrong_renders.empty()) {
      register_wrong_renders(wrong_renders);
      register_tolerance_checks();
    }
  } catch (const std::exception& e) {
    std::cerr << "golden_tests: error: " << e.what() << "\n";
    return 1;
  }
  return RUN_ALL_TESTS();
}
