#include "app/bench_runner.h"

#include <algorithm>
#include <cctype>
#include <ostream>

#include "core/errors.h"

namespace cglab {

namespace {

const std::vector<std::string> kFixedColumns = {"backend",      "knob",          "value",
                                                "ms_per_frame", "rms_error_lsb", "max_error_lsb"};

bool plain_column_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  }) && std::find(kFixedColumns.begin(), kFixedColumns.end(), name) == kFixedColumns.end();
}

}  // namespace

void BenchCsv::row(const std::string& knob, const std::string& value, double ms_per_frame, const ImageError& error,
                   const Metrics& extra) {
  std::vector<std::string> names;
  for (const auto& [name, v] : extra) names.push_back(name);
  if (!extra_names_) {
    for (const auto& name : names) {
      if (!plain_column_name(name)) throw InternalError("bench column '" + name + "' is not a plain column name");
    }
    print_header(names);
  } else if (names != *extra_names_) {
    throw InternalError("bench row " + knob + "=" + value + " has other extra columns than the sweep's first row");
  }
  out_ << backend_ << "," << knob << "," << value << "," << ms_per_frame << "," << error.rms_lsb << ","
       << error.max_lsb;
  for (const auto& [name, v] : extra) out_ << "," << v;
  out_ << "\n";
}

void BenchCsv::finish() {
  if (!extra_names_) print_header({});
}

void BenchCsv::print_header(const std::vector<std::string>& extra_names) {
  for (size_t i = 0; i < kFixedColumns.size(); ++i) out_ << (i ? "," : "") << kFixedColumns[i];
  for (const auto& name : extra_names) out_ << "," << name;
  out_ << "\n";
  extra_names_ = extra_names;
}

}  // namespace cglab
