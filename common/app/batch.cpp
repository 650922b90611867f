#include "app/batch.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "core/files.h"
#include "core/user_text.h"

namespace cglab {

namespace {

constexpr std::size_t kMaxBatchBytes = std::size_t(16) << 20;

std::string string_of(const nlohmann::json& value, const std::string& key) {
  if (!value.is_string()) throw UsageError(key + " must be a string");
  return value.get<std::string>();
}

std::string path_of(const nlohmann::json& value, const std::string& key) {
  std::string path = string_of(value, key);
  if (path.empty()) throw UsageError(key + ": empty path");
  return path;
}

BatchLine parse_line(const nlohmann::json& j) {
  if (!j.is_object()) throw UsageError("not a JSON object");
  BatchLine line;
  for (const auto& [key, value] : j.items()) {
    if (key == "variant") {
      line.variant = string_of(value, key);
    } else if (key == "set") {
      if (!value.is_object()) throw UsageError("set must be an object of parameter values");
      for (const auto& [name, v] : value.items()) {
        if (v.is_string()) {
          line.settings.emplace_back(name, v.get<std::string>());
        } else if (v.is_number()) {
          line.settings.emplace_back(name, v.dump());  // the shortest text that reads back the same number
        } else {
          throw UsageError("set." + name + " must be a string or a number");
        }
      }
    } else if (key == "time") {
      if (!value.is_number()) throw UsageError("time must be a number");
      line.time = value.get<double>();
    } else if (key == "size") {
      line.size = string_of(value, key);
    } else if (key == "out") {
      line.out = path_of(value, key);
    } else if (key == "compare") {
      line.compare = path_of(value, key);
    } else if (key == "diff") {
      line.diff = path_of(value, key);
    } else if (key == "fresh") {
      if (!value.is_boolean()) throw UsageError("fresh must be true or false");
      line.fresh = value.get<bool>();
    } else {
      throw UsageError("unknown key " + quoted_input(key) +
                       did_you_mean(key, {"variant", "set", "time", "size", "out", "compare", "diff", "fresh"}) +
                       " (known: variant, set, time, size, out, compare, diff, fresh)");
    }
  }
  return line;
}

}  // namespace

std::vector<BatchLine> read_batch(const std::string& path) {
  std::string bytes;
  try {
    bytes = read_input_file(path, kMaxBatchBytes);
  } catch (const RuntimeError& e) {  // the batch file is part of the command line
    throw UsageError(std::string("--batch: ") + e.what());
  }
  std::istringstream text(bytes);
  std::vector<BatchLine> lines;
  int number = 0;
  for (std::string line; std::getline(text, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      BatchLine parsed = parse_line(nlohmann::json::parse(line));
      parsed.number = number;
      lines.push_back(std::move(parsed));
    } catch (const nlohmann::json::exception& e) {
      throw UsageError("--batch " + path + " line " + std::to_string(number) + ": not JSON (" + e.what() + ")");
    } catch (const UsageError& e) {
      throw UsageError("--batch " + path + " line " + std::to_string(number) + ": " + e.what());
    }
  }
  if (lines.empty()) throw UsageError("--batch " + path + ": no render in it");
  return lines;
}

}  // namespace cglab
