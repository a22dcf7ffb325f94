// plot_inference(): a rule viewer. Rows are fired rules (plus the aggregate), columns are the
// inputs then the outputs.

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "fuzzy/plot/svg.hpp"
#include "plot/axes.hpp"
#include "plot/curves.hpp"
#include "plot/lookup.hpp"
#include "plot/palette.hpp"
#include "plot/svg_writer.hpp"

namespace fuzzy::plot {
namespace {

constexpr double kPanelWidth = 150, kPanelHeight = 40, kColumnGap = 18, kRowGap = 8;
constexpr double kLeft = 70, kTop = 56, kWeightColumn = 90;
// More rows than this would make a picture nobody reads; the rest are counted in a note.
constexpr std::size_t kMaxRows = 60;
constexpr const char* kInputColour = "#D55E00";

void collect(const Expression& expression, std::vector<const Proposition*>& out) {
    if (expression.kind == Expression::Kind::proposition) {
        // The input panels show input propositions; a chained output's degree is not a
        // membership of an input value, so it has no panel.
        if (!expression.proposition.output) out.push_back(&expression.proposition);
        return;
    }
    if (expression.left) collect(*expression.left, out);
    if (expression.right) collect(*expression.right, out);
}

// Hedges apply innermost last: "not very T" is not(very(T)).
double hedged(const std::vector<Hedge>& hedges, double degree) {
    for (auto h = hedges.rbegin(); h != hedges.rend(); ++h) degree = (*h)(degree);
    return degree;
}

struct Column {
    bool is_input = true;
    std::size_t index = 0;
    Scale x;
    std::string header;
    std::string label;
};

struct Implied {
    const Term* term = nullptr;
    double degree = 0.0;
    Norm::Function implication = nullptr;
    double value = 0.0;  // Sugeno z
};

Scale row_scale(double top_px) { return {0.0, 1.0, top_px + kPanelHeight, top_px}; }

void panel_frame(SvgWriter& svg, const Column& column, double top_px) {
    svg.element("rect", {{"class", "frame"}, {"x", num(column.x.px_min)}, {"y", num(top_px)},
                         {"width", num(kPanelWidth)}, {"height", num(kPanelHeight)}, {"fill", "#f7f7f7"},
                         {"stroke", "#bbbbbb"}});
}

void input_marker(SvgWriter& svg, const Column& column, double top_px, double value) {
    if (!std::isfinite(value)) return;
    const double px = column.x(value);
    svg.element("line", {{"class", "input-marker"}, {"x1", num(px)}, {"y1", num(top_px)}, {"x2", num(px)},
                         {"y2", num(top_px + kPanelHeight)}, {"stroke", kInputColour}, {"stroke-width", "1.5"}});
}

// The antecedent's degree at the input, as MATLAB's rule viewer shows it by filling the term up
// to that level: a horizontal line across the panel, so the rule's weight (the norm of these
// levels) can be read off the row.
void degree_line(SvgWriter& svg, const Column& column, const Scale& y, std::string_view term_name, double degree) {
    if (!std::isfinite(degree)) return;
    const double py = y(degree);
    svg.element("line", {{"class", "antecedent-degree"}, {"data-term", std::string(term_name)},
                         {"data-degree", precise(degree)}, {"x1", num(column.x.px_min)}, {"y1", num(py)},
                         {"x2", num(column.x.px_max)}, {"y2", num(py)}, {"stroke", kInputColour},
                         {"stroke-width", "1"}, {"stroke-dasharray", "4 2"}});
}

void draw_curve(SvgWriter& svg, const std::function<double(double)>& f, const Term& shape, const Column& column,
                const Scale& y, const std::string& colour, std::string_view cls, std::string_view term_name,
                bool outline_only, int samples = 200) {
    const std::vector<Point> points = sample(f, shape, column.x.domain_min, column.x.domain_max, samples);
    if (outline_only) {
        svg.element("path", {{"class", std::string(cls)}, {"data-term", std::string(term_name)},
                             {"d", line_path(points, column.x, y)}, {"fill", "none"}, {"stroke", "#888888"},
                             {"stroke-dasharray", "3 2"}});
    } else {
        svg.element("path", {{"class", std::string(cls)}, {"data-term", std::string(term_name)},
                             {"d", area_path(points, column.x, y)}, {"fill", colour}, {"fill-opacity", "0.45"},
                             {"stroke", colour}});
    }
}

void sugeno_bar(SvgWriter& svg, const Column& column, const Scale& y, double value, double weight) {
    const double px = column.x(value);
    svg.element("line", {{"class", "sugeno-value"}, {"data-value", precise(value)}, {"data-weight", precise(weight)},
                         {"x1", num(px)}, {"y1", num(y(0.0))}, {"x2", num(px)}, {"y2", num(y(std::min(1.0, weight)))},
                         {"stroke", category_colour(0)}, {"stroke-width", "3"}});
}

}  // namespace

std::string plot_inference(const Engine& engine, std::span<const double> inputs, const InferenceOptions& options) {
    require_input_count(engine, inputs.size());
    const Explanation explanation = engine.explain(inputs);
    const std::vector<double>& used = explanation.inputs.size() == inputs.size()
                                          ? explanation.inputs
                                          : std::vector<double>(inputs.begin(), inputs.end());

    // Output axes widen to show Sugeno values and crisp results outside the range.
    std::vector<Range> out_domain;
    for (const OutputVariable& output : engine.outputs()) out_domain.push_back(output.range);
    for (const FiredRule& fired : explanation.fired) {
        for (const FiredRule::Contribution& c : fired.contributions) {
            if (!std::isfinite(c.value) || !engine.outputs()[c.output].defuzzifier->is_weighted()) continue;
            out_domain[c.output].min = std::min(out_domain[c.output].min, c.value);
            out_domain[c.output].max = std::max(out_domain[c.output].max, c.value);
        }
    }

    std::vector<Column> columns;
    double left = kLeft;
    for (std::size_t i = 0; i < engine.inputs().size(); ++i) {
        const InputVariable& v = engine.inputs()[i];
        Range r = v.range;
        if (std::isfinite(used[i])) r = {std::min(r.min, used[i]), std::max(r.max, used[i])};
        columns.push_back({true, i, {r.min, r.max, left, left + kPanelWidth},
                           v.name + " = " + tick_label(used[i], 1e-9), axis_label(v.name, v.unit)});
        left += kPanelWidth + kColumnGap;
    }
    for (std::size_t o = 0; o < engine.outputs().size(); ++o) {
        const OutputVariable& v = engine.outputs()[o];
        const double crisp = o < explanation.outputs.size() ? explanation.outputs[o] : NAN;
        Range r = out_domain[o];
        if (std::isfinite(crisp)) r = {std::min(r.min, crisp), std::max(r.max, crisp)};
        columns.push_back({false, o, {r.min, r.max, left, left + kPanelWidth},
                           v.name + " = " + (std::isfinite(crisp) ? tick_label(crisp, 1e-9) : std::string("nan")),
                           axis_label(v.name, v.unit)});
        left += kPanelWidth + kColumnGap;
    }

    const std::size_t shown = options.rule_rows ? std::min(explanation.fired.size(), kMaxRows) : 0;
    const double width = left + kWeightColumn;
    const double rows_bottom = kTop + static_cast<double>(shown) * (kPanelHeight + kRowGap);
    const double aggregate_top = rows_bottom + kRowGap;
    const double height = options.result_row ? aggregate_top + kPanelHeight + 60 : rows_bottom + 60;

    SvgWriter svg(width, height, "inference of " + engine.name());
    const std::string rows_note = !options.rule_rows               ? ""
                                  : shown < explanation.fired.size() ? " (first " + std::to_string(shown) + " shown)"
                                                                     : "";
    svg.text(kLeft, 18, "inference: " + std::to_string(explanation.fired.size()) + " of " +
                            std::to_string(engine.rule_count()) + " rules fired" + rows_note,
             {{"class", "title"}, {"font-weight", "bold"}});
    for (const Column& column : columns) {
        svg.text((column.x.px_min + column.x.px_max) / 2, kTop - 10, column.header,
                 {{"class", column.is_input ? "column-header input" : "column-header output"},
                  {"text-anchor", "middle"}});
    }
    svg.text(left + 4, kTop - 10, "weight", {{"class", "column-header"}});

    std::vector<std::vector<Implied>> implied(engine.outputs().size());
    for (std::size_t r = 0; r < explanation.fired.size(); ++r) {
        const FiredRule& fired = explanation.fired[r];
        const RuleBlock& block = engine.rule_blocks().at(fired.block);
        const Rule& rule = block.rules.at(fired.rule);
        std::vector<const Proposition*> propositions;
        if (rule.antecedent) collect(*rule.antecedent, propositions);
        // Consequents and contributions come in the same order (Engine::explain).
        for (std::size_t c = 0; c < rule.consequents.size(); ++c) {
            const Proposition& consequent = rule.consequents[c];
            const NamedTerm& term = engine.outputs()[consequent.variable].terms.at(consequent.term);
            const double value = c < fired.contributions.size() ? fired.contributions[c].value : NAN;
            implied[consequent.variable].push_back(
                {term.shape.get(), hedged(consequent.hedges, fired.activation), block.implication.function(), value});
        }
        if (r >= shown) continue;

        const double top = kTop + static_cast<double>(r) * (kPanelHeight + kRowGap);
        const Scale y = row_scale(top);
        svg.open("g", {{"class", "rule-row"}, {"data-block", std::to_string(fired.block)},
                       {"data-rule", std::to_string(fired.rule)}});
        svg.text_element("title", {}, fired.text);
        svg.text(kLeft - 8, top + kPanelHeight / 2 + 4, "rule " + std::to_string(fired.rule + 1),
                 {{"class", "rule-label"}, {"text-anchor", "end"}});
        for (const Column& column : columns) {
            open_panel(svg, column.is_input ? "antecedent" : "consequent", column.x, y);
            panel_frame(svg, column, top);
            if (column.is_input) {
                for (const Proposition* p : propositions) {
                    if (p->variable != column.index) continue;
                    const NamedTerm& term = engine.inputs()[p->variable].terms.at(p->term);
                    const Term& shape = *term.shape;
                    const std::vector<Hedge>& hedges = p->hedges;
                    draw_curve(svg, [&](double v) { return hedged(hedges, shape.membership(v)); }, shape, column, y,
                               category_colour(p->term), "term", term.name, false,
                               hedges.empty() && shape.is_piecewise_linear() ? 0 : 200);
                    degree_line(svg, column, y, term.name, hedged(hedges, shape.membership(used[column.index])));
                }
                input_marker(svg, column, top, used[column.index]);
            } else {
                const OutputVariable& output = engine.outputs()[column.index];
                for (std::size_t c = 0; c < rule.consequents.size(); ++c) {
                    const Proposition& consequent = rule.consequents[c];
                    if (consequent.variable != column.index) continue;
                    const NamedTerm& term = output.terms.at(consequent.term);
                    const Implied& set = implied[column.index].back();
                    if (output.defuzzifier->is_weighted()) {
                        sugeno_bar(svg, column, y, set.value, set.degree);
                    } else {
                        const Term& shape = *term.shape;
                        draw_curve(svg, [&](double v) { return shape.membership(v); }, shape, column, y, "", "term",
                                   term.name, true, shape.is_piecewise_linear() ? 0 : 200);
                        draw_curve(svg, [&](double v) { return set.implication(set.degree, shape.membership(v)); },
                                   shape, column, y, category_colour(consequent.term), "implied", term.name, false);
                    }
                }
            }
            svg.close();
        }
        svg.text(left + 4, top + kPanelHeight / 2 + 4, tick_label(fired.activation, 1e-9), {{"class", "weight"}});
        svg.close();
    }

    if (!options.result_row) {
        if (shown > 0) {
            for (const Column& column : columns) draw_x_axis(svg, column.x, rows_bottom - kRowGap, column.label, 3);
        }
        return svg.finish();
    }

    // The aggregate row.
    const Scale y = row_scale(aggregate_top);
    svg.open("g", {{"class", "aggregate-row"}});
    svg.text(kLeft - 8, aggregate_top + kPanelHeight / 2 + 4, "result", {{"class", "rule-label"}, {"text-anchor", "end"}});
    for (const Column& column : columns) {
        open_panel(svg, column.is_input ? "input" : "aggregate", column.x, y);
        panel_frame(svg, column, aggregate_top);
        if (column.is_input) {
            input_marker(svg, column, aggregate_top, used[column.index]);
        } else {
            const OutputVariable& output = engine.outputs()[column.index];
            const std::vector<Implied>& sets = implied[column.index];
            if (output.defuzzifier->is_weighted()) {
                for (const Implied& set : sets) sugeno_bar(svg, column, y, set.value, set.degree);
            } else if (!sets.empty()) {
                const SNorm aggregation = output.aggregation;
                const auto aggregated = [&](double v) {
                    double result = 0.0;
                    for (const Implied& set : sets) result = aggregation(result, set.implication(set.degree, set.term->membership(v)));
                    return result;
                };
                // The corners of every implied term matter; sample densely instead.
                const std::vector<Point> points = [&] {
                    std::vector<Point> merged;
                    for (const Implied& set : sets) {
                        for (const Point& p : sample(aggregated, *set.term, column.x.domain_min, column.x.domain_max, 0)) {
                            merged.push_back(p);
                        }
                    }
                    for (const Point& p : sample(aggregated, *sets.front().term, column.x.domain_min, column.x.domain_max, 300)) {
                        merged.push_back(p);
                    }
                    std::sort(merged.begin(), merged.end(), [](const Point& p, const Point& q) { return p.x < q.x; });
                    return merged;
                }();
                svg.element("path", {{"class", "aggregated"}, {"d", area_path(points, column.x, y)},
                                     {"fill", category_colour(0)}, {"fill-opacity", "0.45"}, {"stroke", category_colour(0)}});
            }
            const double crisp = column.index < explanation.outputs.size() ? explanation.outputs[column.index] : NAN;
            if (std::isfinite(crisp)) {
                const double px = column.x(crisp);
                svg.element("line", {{"class", "crisp"}, {"data-value", precise(crisp)}, {"x1", num(px)},
                                     {"y1", num(aggregate_top - 3)}, {"x2", num(px)},
                                     {"y2", num(aggregate_top + kPanelHeight + 3)}, {"stroke", "#000000"},
                                     {"stroke-width", "2"}});
            }
            if (sets.empty()) {
                svg.text(column.x.px_min + 4, aggregate_top + 14, "no rule fired", {{"class", "note"}});
            }
        }
        draw_x_axis(svg, column.x, aggregate_top + kPanelHeight, column.label, 3);
        svg.close();
    }
    svg.close();
    return svg.finish();
}

}  // namespace fuzzy::plot
