// --bench: the BenchRunner a demo's bench() sweeps its quality knobs through, and the CSV it prints.
#pragma once
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/demo.h"
#include "app/selection.h"

namespace cglab {

// The CSV of a sweep: backend,knob,value,ms_per_frame,rms_error_lsb,max_error_lsb, then the extra
// named columns of the sweep's first row. One header line, printed with the first row.
// Whole numbers (counts: bytes, samples) are written in full, others with six significant digits.
class BenchCsv {
 public:
  BenchCsv(std::ostream& out, std::string backend) : out_(out), backend_(std::move(backend)) {}
  // Throws InternalError when `extra` names other columns than the first row did, or a name that
  // is not a plain column name ([A-Za-z0-9_]+, none of the fixed ones), or when the knob is not a
  // plain name or the value not one plain name or number (one value per cell).
  void row(const std::string& knob, const std::string& value, double ms_per_frame, const ImageError& error,
           const Metrics& extra);
  void finish();  // a sweep without rows still prints its header
  int rows() const { return rows_; }

 private:
  void print_header(const std::vector<std::string>& extra_names);

  std::ostream& out_;
  std::string backend_;
  std::optional<std::vector<std::string>> extra_names_;  // set by the first row
  int rows_ = 0;
};

// --bench: runs the demo's bench() over the selection's current variant and parameters, each
// measure() in a fresh context of `backend` at this size and animation time, and prints the CSV.
// Throws UsageError for a demo without a quality sweep (its bench() writes no row).
void run_bench(const Selection& selection, const std::string& backend, int width, int height, double time,
               std::ostream& out);

}  // namespace cglab
