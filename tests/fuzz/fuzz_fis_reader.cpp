// Fuzz target: arbitrary bytes as a MATLAB/Octave FIS file (fuzzy::load_fis_from_string, what `fuzzy eval
// x.fis` and `fuzzy convert` read), with the property of reader_round_trip.hpp.
//
// A first byte below 0x10 (no FIS file starts with one) chooses the FisOptions and is not part
// of the file: bit 0 fuzzylite_dialect, bit 1 octave_sugeno_aggregation, bit 2 midpoint
// sampling, bit 3 fuzzylite's 100 samples instead of MATLAB's 101 (what `--format fis-octave` /
// `fis-fuzzylite` choose). Any other first byte starts the file, read with the default options,
// so plain .fis seeds (and fuzzylite's examples, tests/fuzz/fuzz_fis_reader.seeds) work as they
// are and the fuzzer reaches the other readings by prepending a byte.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fis_writer.hpp"
#include "reader_round_trip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzzy::FisOptions options;
    if (size > 0 && data[0] < 0x10U) {
        options.fuzzylite_dialect = (data[0] & 1U) != 0;
        options.octave_sugeno_aggregation = (data[0] & 2U) != 0;
        options.sampling = (data[0] & 4U) != 0 ? fuzzy::Sampling::midpoints : fuzzy::Sampling::endpoints;
        options.resolution = (data[0] & 8U) != 0 ? 100 : fuzzy::kMatlabDefaultResolution;
        ++data;
        --size;
    }
    return fuzzy_fuzz::check_reader(
        std::string_view(reinterpret_cast<const char*>(data), size),
        [&options](std::string_view text, std::string_view source) {
            return fuzzy::load_fis_from_string(text, source, options);
        },
        [](const fuzzy::Engine& engine) { return fuzzy::to_fis(engine); });
}
