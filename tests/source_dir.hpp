// source_dir.hpp — the source tree the tests read their configs, data and scripts from.
#pragma once
#include <string>

namespace testutil {
inline const std::string src = SUNSIM_SOURCE_DIR;
}  // namespace testutil
