// plot_variable(): every term of one variable over its range, with a legend.

#include <algorithm>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/plot/svg.hpp"
#include "fuzzy/term/constant.hpp"
#include "plot/axes.hpp"
#include "plot/curves.hpp"
#include "plot/palette.hpp"
#include "plot/svg_writer.hpp"

namespace fuzzy::plot {
namespace {

constexpr double kWidth = 640, kHeight = 300;
constexpr double kLeft = 70, kRight = 490, kTop = 36, kBottom = 240;

struct VariableView {
    std::string kind;  // "input" or "output"
    const std::string* name;
    const std::string* unit;
    const std::string* description;
    Range range;
    const std::vector<NamedTerm>* terms;
};

VariableView find_variable(const Engine& engine, std::string_view name) {
    if (const auto i = engine.find_input(name)) {
        const InputVariable& v = engine.inputs()[*i];
        return {"input", &v.name, &v.unit, &v.description, v.range, &v.terms};
    }
    if (const auto o = engine.find_output(name)) {
        const OutputVariable& v = engine.outputs()[*o];
        return {"output", &v.name, &v.unit, &v.description, v.range, &v.terms};
    }
    throw Error("", "", "no variable called '" + std::string(name) + "'");
}

const ConstantTerm* as_constant(const Term& term) { return dynamic_cast<const ConstantTerm*>(&term); }

}  // namespace

std::string plot_variable(const Engine& engine, std::string_view name) {
    const VariableView view = find_variable(engine, name);
    // Constants outside the range still get a marker: widen the axis to show them.
    Range domain = view.range;
    double top = 1.0;
    for (const NamedTerm& term : *view.terms) {
        if (const ConstantTerm* constant = as_constant(*term.shape)) {
            domain.min = std::min(domain.min, constant->constant());
            domain.max = std::max(domain.max, constant->constant());
        }
        top = std::max(top, term.shape->height());
    }
    const Scale x{domain.min, domain.max, kLeft, kRight};
    const Scale y{0.0, top, kBottom, kTop};

    SvgWriter svg(kWidth, kHeight, view.kind + " " + *view.name);
    svg.text(kLeft, 20, view.kind + " " + *view.name + (view.description->empty() ? "" : ": " + *view.description),
             {{"class", "title"}, {"font-weight", "bold"}});
    open_panel(svg, "variable", x, y);
    draw_x_axis(svg, x, kBottom, axis_label(*view.name, *view.unit));
    draw_y_axis(svg, y, kLeft, "membership");

    std::size_t legend_row = 0;
    for (std::size_t t = 0; t < view.terms->size(); ++t) {
        const NamedTerm& term = (*view.terms)[t];
        const std::string colour = category_colour(t);
        const std::string dash = category_dash(t);
        const double legend_y = kTop + 8 + 18 * static_cast<double>(legend_row++);
        std::string legend = term.name;
        if (const ConstantTerm* constant = as_constant(*term.shape)) {
            const std::string px = num(x(constant->constant()));
            std::string d = "M";
            d.append(px).append(" ").append(num(y(0.0))).append(" V").append(num(y(term.shape->height())));
            svg.element("path", {{"class", "term constant"}, {"data-term", term.name},
                                 {"d", d},
                                 {"stroke", colour}, {"stroke-width", "2"}, {"stroke-dasharray", dash}, {"fill", "none"}});
            legend.append(" = ").append(tick_label(constant->constant(), 1e-9));
        } else if (term.shape->is_sugeno()) {
            legend.append(" (").append(term.shape->type_name()).append(", not drawn)");
        } else {
            const Term& shape = *term.shape;
            const std::vector<Point> points =
                sample([&shape](double v) { return shape.membership(v); }, shape, domain.min, domain.max,
                       shape.is_piecewise_linear() ? 0 : 400);
            svg.element("path", {{"class", "term"}, {"data-term", term.name}, {"d", line_path(points, x, y)},
                                 {"stroke", colour}, {"stroke-width", "2"}, {"stroke-dasharray", dash}, {"fill", "none"}});
        }
        svg.element("line", {{"class", "legend-swatch"}, {"x1", num(kRight + 15)}, {"y1", num(legend_y - 4)},
                             {"x2", num(kRight + 35)}, {"y2", num(legend_y - 4)}, {"stroke", colour},
                             {"stroke-width", "2"}, {"stroke-dasharray", dash}});
        svg.text(kRight + 40, legend_y, legend, {{"class", "legend-label"}});
    }
    if (view.terms->empty()) svg.text(kRight + 15, kTop + 8, "(no terms)", {{"class", "legend-label"}});
    svg.close();
    return svg.finish();
}

}  // namespace fuzzy::plot
