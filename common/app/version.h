// What --version prints: the project's version (project(VERSION) in CMakeLists.txt) and the git
// commit the build was configured at (cmake re-runs pick up a new one), where git knew it.
#pragma once
#include <string>

namespace cglab {

std::string version_text();  // "0.1 (commit 1a2b3c4d5e6f)", or "0.1" outside a git checkout

}  // namespace cglab
