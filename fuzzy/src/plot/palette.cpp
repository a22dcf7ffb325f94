#include "plot/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace fuzzy::plot {
namespace {

// Okabe & Ito (2008), "Color Universal Design": blue, orange, bluish green, vermillion,
// reddish purple, sky blue, black.
constexpr std::array<const char*, 7> kCategories = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                                    "#CC79A7", "#56B4E9", "#000000"};

constexpr std::array<const char*, 4> kDashes = {"", "6 3", "2 2", "8 3 2 3"};

struct Rgb {
    double r, g, b;
};

// Viridis (matplotlib) sampled at t = 0, 1/8, ..., 1.
constexpr std::array<Rgb, 9> kViridis = {{{68, 1, 84},
                                          {71, 45, 123},
                                          {59, 82, 139},
                                          {44, 114, 142},
                                          {33, 145, 140},
                                          {39, 173, 129},
                                          {92, 200, 99},
                                          {170, 220, 50},
                                          {253, 231, 37}}};

}  // namespace

std::string category_colour(std::size_t index) { return kCategories[index % kCategories.size()]; }

std::string category_dash(std::size_t index) {
    return kDashes[(index / kCategories.size()) % kDashes.size()];
}

std::string sequential_colour(double t) {
    if (std::isnan(t)) return kMissingColour;
    t = std::clamp(t, 0.0, 1.0) * (kViridis.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(t), kViridis.size() - 2);
    const double f = t - static_cast<double>(i);
    const Rgb& a = kViridis[i];
    const Rgb& b = kViridis[i + 1];
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x",
                  static_cast<unsigned>(std::lround(a.r + f * (b.r - a.r))),
                  static_cast<unsigned>(std::lround(a.g + f * (b.g - a.g))),
                  static_cast<unsigned>(std::lround(a.b + f * (b.b - a.b))));
    return buffer;
}

}  // namespace fuzzy::plot
