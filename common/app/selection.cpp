#include "app/selection.h"

#include "app/frame_runner.h"
#include "core/errors.h"
#include "core/user_text.h"

namespace cglab {

Selection::Selection(const DemoFactory& factory, Settings overrides)
    : factory_(factory),
      probe_(factory()),
      info_(probe_->info()),
      overrides_(std::move(overrides)),
      params_(info_.params) {}

int Selection::find_variant(const std::optional<std::string>& name) const {
  if (!name) return 0;
  if (name->empty()) throw UsageError("empty variant name (leave the variant out for the first)");
  std::string known;
  std::vector<std::string> names;
  for (size_t i = 0; i < info_.variants.size(); ++i) {
    if (info_.variants[i].name == *name) return static_cast<int>(i);
    known += (known.empty() ? "" : ", ") + info_.variants[i].name;
    names.push_back(info_.variants[i].name);
  }
  throw UsageError("unknown variant " + quoted_input(*name) + did_you_mean(*name, names) + " (known: " + known + ")");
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
