// What a run shows: the demo's declaration (read from a probe instance that never gets a context),
// the current variant and its parameter values, always valid. The program, the window session
// and the bench runner share one; each changes it only through these calls.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "app/demo.h"

namespace cglab {

class Selection {
 public:
  // `overrides` (--set) apply over every variant's preset.
  Selection(const DemoFactory& factory, Settings overrides);
  Selection(const Selection&) = delete;  // params_ points into info_
  Selection& operator=(const Selection&) = delete;

  const DemoInfo& info() const { return info_; }
  const Demo& demo() const { return *probe_; }
  std::unique_ptr<Demo> new_demo() const { return factory_(); }  // an instance for a context

  // The variant named `name` (the first when none is named); throws UsageError for an empty or
  // unknown name, suggesting the nearest and listing the known ones.
  int find_variant(const std::optional<std::string>& name) const;
  // The variant's preset over the defaults, then the overrides, then `settings`, then the demo's
  // validate(). Throws UsageError naming the rejected value or combination.
  ParamValues configured(int variant, const Settings& settings = {}) const;
  void select(int variant, const ParamValues& params);  // `params` as configured() made them
  void select(int variant) { select(variant, configured(variant)); }

  int variant() const { return variant_; }
  const std::string& variant_name() const { return info_.variants[variant_].name; }
  std::string where() const { return info_.name + "/" + variant_name(); }  // "demo/variant"

  // The values the frame draws with. The window's panel edits them, then calls validate().
  ParamValues& params() { return params_; }
  const ParamValues& params() const { return params_; }
  void validate() const { probe_->validate(params_); }  // throws UsageError
  FramebufferNeeds needs() const { return probe_->needs(params_); }
  FramebufferNeeds needs(const ParamValues& params) const { return probe_->needs(params); }

 private:
  DemoFactory factory_;
  std::unique_ptr<Demo> probe_;
  DemoInfo info_;
  Settings overrides_;
  ParamValues params_;
  int variant_ = 0;
};

}  // namespace cglab
