// A live edit of one parameter that respects limits depending on other parameters (far > near,
// S · blinn_factor ≤ 128): the window's panel drags a slider through here, so it stops at the
// limit instead of snapping back to where the drag began.
#pragma once
#include <functional>
#include <string>

#include "core/params.h"

namespace cglab {

// Sets `name` to `text` if ParamValues::set and then `check` (the demo's validate(); throws
// UsageError) accept it, and returns "". Otherwise a number goes to the accepted value nearest to
// `text` on the way from its current value (bisection to the limit, shown with six significant digits,
// whole numbers for an integral one), a choice keeps its value, and the return is why: "stopped at VALUE:
// REASON" or the reason alone where it kept its value. `params` always ends valid for `check`.
std::string set_towards(ParamValues& params, const std::string& name, const std::string& text,
                        const std::function<void()>& check);
// The same for a number from a slider, with every digit it has.
std::string set_towards(ParamValues& params, const std::string& name, double value, const std::function<void()>& check);

}  // namespace cglab
