#pragma once

#include "fuzzy/defuzzifier.hpp"

namespace fuzzy {

/// Base of the defuzzifiers that sample the aggregated set at `resolution` midpoints
/// x_i = min + (i + 0.5) (max - min) / resolution, i = 0 .. resolution - 1, as fuzzylite does,
/// so that results can be compared with fuzzylite's at the same resolution.
class IntegralDefuzzifier : public Defuzzifier {
public:
    explicit IntegralDefuzzifier(int resolution) noexcept : resolution_(resolution) {}
    [[nodiscard]] int resolution() const noexcept final { return resolution_; }

private:
    int resolution_;
};

}  // namespace fuzzy
