#pragma once

#include <string_view>

#include "fuzzy/engine.hpp"

namespace fuzzy::detail {

/// Throws `fuzzy::Error` naming the first rule that fuzzylite 6 would refuse or read with
/// another meaning: a hedge fuzzylite lacks (cubed, cube_root), or, in an engine with
/// independent consequent hedging, a hedged consequent followed by another (fuzzylite passes
/// the hedged degree on). `format` ("FLL", "FCL") goes into the message.
void check_rules_for_fuzzylite(const Engine& engine, std::string_view format);

}  // namespace fuzzy::detail
