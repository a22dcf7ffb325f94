#pragma once

/// Umbrella header: everything a user of the library needs.
#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fld_reader.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"
