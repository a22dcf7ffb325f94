#include <array>
#include <limits>
#include <string>

#include "fuzzy/term.hpp"
#include "fuzzy/term/bell.hpp"
#include "fuzzy/term/constant.hpp"
#include "fuzzy/term/discrete.hpp"
#include "fuzzy/term/gaussian.hpp"
#include "fuzzy/term/gaussian_product.hpp"
#include "fuzzy/term/linear.hpp"
#include "fuzzy/term/ramp.hpp"
#include "fuzzy/term/rectangle.hpp"
#include "fuzzy/term/sigmoid.hpp"
#include "fuzzy/term/trapezoid.hpp"
#include "fuzzy/term/triangle.hpp"
#include "term/parameter_check.hpp"

namespace fuzzy {

double Term::value(std::span<const double>) const noexcept {
    return std::numeric_limits<double>::quiet_NaN();
}

namespace {

using Factory = std::shared_ptr<const Term> (*)(std::span<const double>, double, std::size_t);

template <auto Create>
std::shared_ptr<const Term> ignore_inputs(std::span<const double> p, double h, std::size_t) {
    return Create(p, h);
}

struct TermType {
    std::string_view name;
    Factory create;
};

// Adding a term type: one header and source in term/, and one line here.
constexpr std::array kTermTypes{
    TermType{"Triangle", &ignore_inputs<&TriangleTerm::create>},
    TermType{"Trapezoid", &ignore_inputs<&TrapezoidTerm::create>},
    TermType{"Rectangle", &ignore_inputs<&RectangleTerm::create>},
    TermType{"Ramp", &ignore_inputs<&RampTerm::create>},
    TermType{"Gaussian", &ignore_inputs<&GaussianTerm::create>},
    TermType{"GaussianProduct", &ignore_inputs<&GaussianProductTerm::create>},
    TermType{"Bell", &ignore_inputs<&BellTerm::create>},
    TermType{"Sigmoid", &ignore_inputs<&SigmoidTerm::create>},
    TermType{"Discrete", &ignore_inputs<&DiscreteTerm::create>},
    TermType{"Constant", &ignore_inputs<&ConstantTerm::create>},
    TermType{"Linear", &LinearTerm::create},
};

}  // namespace

std::shared_ptr<const Term> make_term(std::string_view type, std::span<const double> parameters,
                                      double height, std::size_t input_count) {
    if (!(height >= 0.0 && height <= 1.0)) {
        detail::parameter_error("term height must lie in [0, 1]");
    }
    for (const TermType& entry : kTermTypes) {
        if (entry.name == type) return entry.create(parameters, height, input_count);
    }
    std::string known;
    for (const TermType& entry : kTermTypes) {
        known += (known.empty() ? "" : ", ") + std::string(entry.name);
    }
    detail::parameter_error("unknown term type '" + std::string(type) + "' (known: " + known + ")");
}

std::vector<std::string_view> term_type_names() {
    std::vector<std::string_view> names;
    for (const TermType& entry : kTermTypes) names.push_back(entry.name);
    return names;
}

}  // namespace fuzzy
