#include "app/selection.h"

#include "app/frame_runner.h"
#include "core/errors.h"

namespace cglab {

Selection::Selection(const DemoFactory& factory, Settings overrides)
    : factory_(factory),
      probe_(factory()),
      info_(probe_->info()),
      overrides_(std::move(overrides)),
      params_(info_.params) {}

int Selection::find_variant(const std::string& name) const {
  if (name.empty()) return 0;
  std::string known;
  for (size_t i = 0; i < info_.variants.size(); ++i) {
    if (info_.variants[i].name == name) return static_cast<int>(i);
    known += (known.empty() ? "" : ", ") + info_.variants[i].name;
  }
  throw UsageError("unknown variant '" + name + "' (known: " + known + ")");
}

ParamValues Selection::configured(int variant, const Settings& settings) const {
  ParamValues next = params_;
  Settings all = overrides_;
  all.insert(all.end(), settings.begin(), settings.end());
  configure(next, *probe_, info_.variants.at(variant), all);
  return next;
}

void Selection::select(int variant, const ParamValues& params) {
  params_ = params;
  variant_ = variant;
}

}  // namespace cglab
