#include "app/cli.h"

#include <fcntl.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <regex>

#include "app/demo.h"
#include "app/program.h"
#include "app/version.h"
#include "backends/backend.h"
#include "core/errors.h"
#include "core/image.h"
#include "core/user_text.h"

namespace cglab {

namespace {

const char* kControls =
    "\nWindow controls: Esc quit, Right/N next variant, Left/P previous variant, H show/hide the\n"
    "parameter panel, S save a screenshot (<demo>-<variant>-N.png), Space pause the animation.\n"
    "Exit codes: 0 ok, 1 comparison failed or runtime error, 2 usage error.\n";

// --help's examples, with this demo's own variant and parameter names.
std::string examples(const DemoInfo& info) {
  const std::string& first = info.variants.front().name;
  const std::string& last = info.variants.back().name;
  std::string set;
  if (!info.params.empty()) set = " --set " + info.params.front().name + "=" + info.params.front().default_value;
  const std::string n = "  " + info.name;
  return "Examples:\n" + n + " --variant " + last +
         "\n      in a window; the panel changes the variant and the parameters live\n" + n + " --headless --variant " +
         first + set + " --out " + first + ".png\n      off-screen, a parameter given with --set, the frame as PNG\n" +
         n + " --list-variants --long\n      every variant and what it shows\n" + n + " --variant " + last +
         " --list-params\n      the parameters with their values in that variant\n" + n +
         " --headless --size 256x256 --variant " + first + " --compare golden/" + info.name + "/" + first +
         ".png --json\n      compared with its golden (the goldens are 256x256), the numbers as JSON\n";
}

// An argument CLI11 did not take: an unknown option, suggesting the nearest known one.
[[noreturn]] void refuse_extra(const CLI::App& app, const std::string& extra) {
  if (extra.rfind("-", 0) != 0) throw UsageError("unexpected argument " + quoted_input(extra));
  const std::string typed = extra.substr(0, extra.find('='));
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const auto& name : option->get_lnames()) names.push_back("--" + name);
  }
  throw UsageError("unknown option " + quoted_input(typed) + did_you_mean(typed, names) + " (see --help)");
}

// The checks CLI11 cannot express: options that exclude or need each other.
void check_combinations(const CLI::App& app, const Options& o) {
  const auto given = [&](const char* option) { return app.get_option(option)->count() > 0; };
  if (o.headless && !o.backend.empty()) throw UsageError("--headless and --backend exclude each other");
  if (o.long_listing && !o.list_variants) throw UsageError("--long is for --list-variants");
  for (const char* path_option : {"--out", "--compare", "--diff", "--batch"}) {
    if (given(path_option) && app.get_option(path_option)->as<std::string>().empty())
      throw UsageError(std::string(path_option) + ": empty path");
  }
  if (o.bench && (!o.out.empty() || !o.compare.empty() || o.json)) {
    throw UsageError("--bench prints CSV; it takes no --out, --compare or --json");
  }
  if (given("--frames") && !uses_window(o)) throw UsageError("--frames is for the window backend");
  if (!o.diff.empty() && o.compare.empty()) throw UsageError("--diff needs --compare");
  if (!std::isfinite(o.time)) throw UsageError("--time must be a finite number");
  if (!o.batch.empty()) {
    for (const char* option : {"--variant", "--set", "--time", "--out", "--compare", "--diff", "--json", "--bench",
                               "--list-variants", "--long", "--list-params", "--list-backends"}) {
      if (given(option))
        throw UsageError(std::string("--batch takes each render's settings from its file, not ") + option);
    }
    if (uses_window(o) && o.frames == 0) throw UsageError("--batch in a window needs --frames N (frames per render)");
  }
}

// A closed stdin, stdout or stderr (`>&-`) gets /dev/null opened read-only in its place, so that no
// file this run opens takes its number (the JSON would land in a PNG) and a write to it fails.
void occupy_closed_standard_streams() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int placeholder = open("/dev/null", O_RDONLY);
    if (placeholder >= 0 && placeholder != fd) {
      dup2(placeholder, fd);
      close(placeholder);
    }
  }
}

// What never reached stdout (a full disk, a closed descriptor) makes a successful run a failed one.
int check_stdout(const std::string& name, int code) {
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && !std::ferror(stdout) && std::cout.good()) return code;
  if (code != 0) return code;  // the run's own failure is the one line
  std::cerr << name << ": error: cannot write to stdout" << (flushed ? "" : std::string(": ") + std::strerror(error))
            << "\n";
  return 1;
}

}  // namespace

std::pair<int, int> parse_size(const std::string& text, const std::string& what) {
  static const std::regex form("([0-9]{1,6})x([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw UsageError(what + " expects WxH (e.g. 256x256), got " + quoted_input(text));
  const int width = std::stoi(m[1]), height = std::stoi(m[2]);
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    throw UsageError(what + " " + quoted_input(text) + ": each side must be 1.." + std::to_string(kMaxImageSide));
  }
  return {width, height};
}

bool uses_window(const Options& o) { return !o.headless && (o.backend.empty() || o.backend == "window"); }

std::string choose_backend(const Options& o) {
  const auto built = built_backends();
  if (o.headless) {
    for (const auto& b : built) {
      if (is_headless(b)) return b;
    }
    throw RuntimeError("no headless backend was built");
  }
  const std::string name = o.backend.empty() ? "window" : o.backend;
  if (std::find(built.begin(), built.end(), name) == built.end()) {
    std::string list;
    for (const auto& b : built) list += (list.empty() ? "" : ", ") + b;
    throw RuntimeError("backend " + name + " was not built in this copy (built: " + list + ")");
  }
  return name;
}

namespace {

// run_demo without the final check of stdout.
int run_demo_unchecked(const std::string& name, int argc, char** argv, const DemoFactory& factory) {
  try {
    Options o;
    std::string size = "512x512", variant;
    const auto info = factory()->info();
    CLI::App app(info.name + " — lecture " + info.section + ": " + info.summary, info.name);
    app.add_option("--backend", o.backend, "window|osmesa|egl (default window)")
        ->check(CLI::IsMember({"window", "osmesa", "egl"}));
    app.add_flag("--headless", o.headless, "render off-screen: osmesa, or egl where OSMesa is not built");
    app.add_option("--variant", variant, "variant to render (default: the first)");
    app.add_flag("--list-variants", o.list_variants, "print one variant name per line");
    app.add_flag("--long", o.long_listing, "with --list-variants: each name, a tab and what the variant shows");
    app.add_flag("--list-params", o.list_params,
                 "print one line per parameter: name, its value in the variant (with --set), min|choices, max, "
                 "meaning");
    app.add_flag("--list-backends", o.list_backends, "print the backends this build has");
    app.add_option("--size", size, "WxH (default 512x512)");
    app.add_option("--time", o.time, "animation time of the rendered frame in seconds")->check(CLI::NonNegativeNumber);
    app.add_option("--frames", o.frames, "window: exit after N frames (0 = until closed)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--set", o.sets, "KEY=VALUE, repeatable");
    app.add_option("--out", o.out, "write the final frame to FILE.png");
    app.add_option("--compare", o.compare, "compare the frame with GOLDEN.png");
    app.add_option("--diff", o.diff, "with --compare: write the amplified difference to FILE.png");
    app.add_flag("--json", o.json, "print one JSON object about the run");
    app.add_flag("--bench", o.bench, "print the quality sweep as CSV");
    app.add_option("--batch", o.batch,
                   "render every line of FILE (one JSON object each: variant, set, time, size, out, compare, diff, "
                   "fresh) in this process; prints one JSON line per render");
    const std::vector<DemoCommand> commands = factory()->commands();
    std::vector<std::string> command_values(commands.size());
    for (size_t i = 0; i < commands.size(); ++i) {
      app.add_option(commands[i].option, command_values[i], commands[i].help)->type_name(commands[i].value_name);
    }
    bool version = false;
    app.add_flag("--version", version, "print the version and the commit it was built from");
    app.footer(examples(info) + kControls);
    app.allow_extras();  // refused below, with the nearest known option
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return 0;
    } catch (const CLI::ParseError& e) {
      throw UsageError(e.what());
    }
    if (!app.remaining().empty()) refuse_extra(app, app.remaining().front());
    if (version) {
      std::cout << info.name << " (cglab) " << version_text() << "\n";
      return 0;
    }
    if (app.get_option("--variant")->count() > 0) o.variant = variant;
    check_combinations(app, o);
    std::tie(o.width, o.height) = parse_size(size, "--size");
    for (size_t i = 0; i < commands.size(); ++i) {
      if (app.get_option(commands[i].option)->count() == 0) continue;
      size_t given = 0;
      for (const CLI::Option* option : app.get_options()) given += option->count();
      if (given != 1) throw UsageError(commands[i].option + " takes no other options");
      commands[i].run(command_values[i], std::cout);
      return 0;
    }
    Program program(factory, std::move(o));
    return program.run();
  } catch (const UsageError& e) {  // escaped(): whatever a message echoes, it stays one line
    std::cerr << name << ": usage: " << escaped(e.what()) << "\n";
    return 2;
  } catch (const InternalError& e) {
    std::cerr << name << ": internal error: " << escaped(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << escaped(e.what()) << "\n";
    return 1;
  }
}

}  // namespace

int run_demo(int argc, char** argv, const DemoFactory& factory) {
  occupy_closed_standard_streams();
  std::string name = argc > 0 ? argv[0] : "demo";
  name = name.substr(name.find_last_of('/') + 1);
  return check_stdout(name, run_demo_unchecked(name, argc, argv, factory));
}

}  // namespace cglab
