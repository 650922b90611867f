// What the messages do with text a user typed (a variant, a parameter, a path, an option): echoed
// with its control characters escaped, so that every failure stays one line on stderr; and the
// known name a mistyped one was most likely meant to be.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace cglab {

// `text` with control characters (bytes 0x00..0x1f and 0x7f) written as \n, \t, \r or \xNN.
std::string escaped(std::string_view text);
// escaped(text) in single quotes: how a message names what the user typed.
std::string quoted_input(std::string_view text);

// The candidate nearest to `typed` when it is a likely typo of it (optimal string alignment
// distance, a swap of two neighbours counting one: at most 1 for names up to 4 characters, 2 up
// to 8, else 3, and less than half the length); "" when none is that close.
std::string nearest_name(std::string_view typed, const std::vector<std::string>& candidates);
// " (did you mean 'x'?)" for the nearest_name, "" when there is none.
std::string did_you_mean(std::string_view typed, const std::vector<std::string>& candidates);

// The shortest decimal text that reads back as exactly `value` (std::to_chars).
std::string shortest_number(double value);

}  // namespace cglab
