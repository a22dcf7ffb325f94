// Fuzz target: arbitrary bytes as a MATLAB/Octave FIS file (fuzzy::load_fis_from_string, what `fuzzy eval
// x.fis` and `fuzzy convert` read), with the property of reader_round_trip.hpp.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fis_writer.hpp"
#include "reader_round_trip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzzy_fuzz::check_reader(
        std::string_view(reinterpret_cast<const char*>(data), size),
        [](std::string_view text, std::string_view source) { return fuzzy::load_fis_from_string(text, source); },
        [](const fuzzy::Engine& engine) { return fuzzy::to_fis(engine); });
}
