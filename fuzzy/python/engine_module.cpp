// fuzzyengine._core: the Python face of fuzzy::Engine. A thin layer: every computation is the
// C++ library's; this file converts arguments and results, releases the GIL around the long
// calls and maps fuzzy::Error to fuzzyengine.FuzzyError with the same message as the CLI.

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "python_error.hpp"
#include "fuzzy/io/any_format.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace py = pybind11;

namespace {

// A C-contiguous float64 array is passed through as it is; anything else is converted once.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::dict term_dict(const fuzzy::NamedTerm& term) {
    py::dict d;
    d["name"] = term.name;
    d["type"] = std::string(term.shape->type_name());
    d["parameters"] = term.shape->parameters();
    return d;
}

py::list terms_list(const std::vector<fuzzy::NamedTerm>& terms) {
    py::list list;
    for (const fuzzy::NamedTerm& t : terms) list.append(term_dict(t));
    return list;
}

// The fields inputs and outputs have in common (the two types share no base).
template <typename Variable>
py::dict variable_dict(const Variable& v) {
    py::dict d;
    d["name"] = v.name;
    // A FIS file's own name ('LDL-Level') when `name` is its rule-language form; else "".
    d["original_name"] = v.original_name;
    d["unit"] = v.unit;
    d["description"] = v.description;
    d["range"] = py::make_tuple(v.range.min, v.range.max);
    d["lock_range"] = v.lock_range;
    d["terms"] = terms_list(v.terms);
    return d;
}

py::dict input_dict(const fuzzy::InputVariable& v) { return variable_dict(v); }

py::dict output_dict(const fuzzy::OutputVariable& v) {
    py::dict d = variable_dict(v);
    d["lock_previous"] = v.lock_previous;
    d["default_value"] = v.default_value;
    d["aggregation"] = std::string(v.aggregation.name());
    d["defuzzifier"] = v.defuzzifier ? std::string(v.defuzzifier->type_name()) : std::string();
    return d;
}

// One row of inputs, in input order, from a dict by name or from a sequence/array.
std::vector<double> row_of(const fuzzy::Engine& engine, const py::handle& inputs) {
    const std::size_t k = engine.inputs().size();
    if (py::isinstance<py::dict>(inputs)) {
        // As Engine::evaluate(map) reads them: an unknown or missing input is an error.
        std::vector<double> row(k);
        std::vector<bool> given(k, false);
        for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(inputs)) {
            const std::size_t index = engine.input_index(py::cast<std::string>(key));
            row[index] = py::cast<double>(value);
            given[index] = true;
        }
        for (std::size_t i = 0; i < k; ++i) {
            if (!given[i]) {
                throw fuzzy::Error(engine.source(), "", "missing value for input '" + engine.inputs()[i].name + "'");
            }
        }
        return row;
    }
    const DoubleArray array = DoubleArray::ensure(inputs);
    if (!array || array.ndim() != 1 || static_cast<std::size_t>(array.size()) != k) {
        throw py::value_error("expected a dict by input name or a sequence of " + std::to_string(k) +
                              " numbers (one per input, in input order)");
    }
    return {array.data(), array.data() + k};
}

py::dict evaluate_dict(const fuzzy::Engine& engine, const py::dict& inputs) {
    std::map<std::string, double, std::less<>> by_name;
    for (const auto& [key, value] : inputs) by_name[py::cast<std::string>(key)] = py::cast<double>(value);
    const std::map<std::string, double, std::less<>> out = engine.evaluate(by_name);
    py::dict result;  // in output order
    for (const fuzzy::OutputVariable& v : engine.outputs()) result[py::str(v.name)] = out.find(v.name)->second;
    return result;
}

py::array_t<double> evaluate_row(const fuzzy::Engine& engine, const py::object& inputs) {
    const std::vector<double> row = row_of(engine, inputs);
    const std::vector<double> out = engine.evaluate(row);
    py::array_t<double> result(static_cast<py::ssize_t>(out.size()));
    std::copy(out.begin(), out.end(), result.mutable_data());
    return result;
}

py::array_t<double> evaluate_batch(const fuzzy::Engine& engine, const DoubleArray& inputs, unsigned threads) {
    const auto k = static_cast<py::ssize_t>(engine.inputs().size());
    const auto m = static_cast<py::ssize_t>(engine.outputs().size());
    if (inputs.ndim() != 2 || inputs.shape(1) != k) {
        throw py::value_error("expected an array of shape (n, " + std::to_string(k) + "): one row per case, " +
                              std::to_string(k) + " inputs per row in input order");
    }
    const py::ssize_t n = inputs.shape(0);
    py::array_t<double> outputs({n, m});
    const std::span<const double> in(inputs.data(), static_cast<std::size_t>(n * k));
    const std::span<double> out(outputs.mutable_data(), static_cast<std::size_t>(n * m));
    {
        // The arrays are owned by this frame and the caller; the engine is immutable.
        const py::gil_scoped_release release;
        engine.evaluate_batch(in, out, threads);
    }
    return outputs;
}

py::dict explain(const fuzzy::Engine& engine, const py::object& inputs) {
    const std::vector<double> row = row_of(engine, inputs);
    const fuzzy::Explanation e = engine.explain(row);
    py::dict result;
    py::dict in;
    for (std::size_t i = 0; i < e.inputs.size(); ++i) in[py::str(engine.inputs()[i].name)] = e.inputs[i];
    result["inputs"] = in;
    py::list fired;
    for (const fuzzy::FiredRule& f : e.fired) {
        py::dict rule;
        rule["block"] = f.block;
        rule["rule"] = f.rule;
        rule["text"] = f.text;
        rule["activation"] = f.activation;
        py::list contributions;
        for (const fuzzy::FiredRule::Contribution& c : f.contributions) {
            py::dict d;
            d["output"] = engine.outputs()[c.output].name;
            d["term"] = c.term;
            d["value"] = c.value;
            d["share"] = c.share;
            contributions.append(d);
        }
        rule["contributions"] = contributions;
        fired.append(rule);
    }
    result["fired"] = fired;
    py::dict out;
    for (std::size_t o = 0; o < e.outputs.size(); ++o) out[py::str(engine.outputs()[o].name)] = e.outputs[o];
    result["outputs"] = out;
    return result;
}

py::list names(const auto& variables) {
    py::list list;
    for (const auto& v : variables) list.append(v.name);
    return list;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "Compiled core of fuzzyengine (use the fuzzyengine package, not this module).";

    const py::object value_error = py::module_::import("builtins").attr("ValueError");
    // Leaked on purpose: a static py::object would be released after the interpreter is gone.
    static const py::handle error = py::exception<fuzzy::Error>(m, "FuzzyError", value_error.ptr()).release();
    fuzzy::python::translate_errors_to(error);

    m.def("load_text", &fuzzy::load_any_from_string, py::arg("text"), py::arg("source"), py::arg("format"),
          "Compile rule-file text (bytes or str) in FORMAT; errors name SOURCE as the CLI does.");
    m.def("input_formats", &fuzzy::input_formats, "The formats load() reads.");
    m.def("output_formats", &fuzzy::output_formats, "The formats Engine.to_text() writes.");
    m.def("input_format_of", [](const std::string& path, const std::string& format) {
        return fuzzy::input_format_of(path, format);
    }, py::arg("path"), py::arg("format") = "", "The format load() reads PATH in: FORMAT, else by extension.");

    py::class_<fuzzy::Engine>(m, "Engine", R"doc(A compiled, immutable fuzzy inference engine.

Make one with fuzzyengine.load(). An Engine is thread-safe: evaluate_batch releases the GIL,
so several Python threads may evaluate at once. It pickles as its JSON text.)doc")
        .def_property_readonly("name", &fuzzy::Engine::name)
        .def_property_readonly("description", &fuzzy::Engine::description)
        .def_property_readonly("source", &fuzzy::Engine::source, "The file it was read from, or '<string>'.")
        .def_property_readonly("type", [](const fuzzy::Engine& e) { return std::string(fuzzy::to_string(e.type())); },
                               "The inference, as fuzzylite names it: Mamdani, Larsen, Takagi-Sugeno, Tsukamoto, Inverse Tsukamoto or Hybrid.")
        .def_property_readonly("rule_count", &fuzzy::Engine::rule_count)
        .def_property_readonly("inputs", [](const fuzzy::Engine& e) {
            py::list list;
            for (const fuzzy::InputVariable& v : e.inputs()) list.append(input_dict(v));
            return list;
        }, "The input variables in input order: dicts with name, unit, description, range, lock_range, terms.")
        .def_property_readonly("outputs", [](const fuzzy::Engine& e) {
            py::list list;
            for (const fuzzy::OutputVariable& v : e.outputs()) list.append(output_dict(v));
            return list;
        }, "The output variables in output order: dicts with name, range, defuzzifier, default_value, terms, ...")
        .def_property_readonly("input_names", [](const fuzzy::Engine& e) { return names(e.inputs()); })
        .def_property_readonly("output_names", [](const fuzzy::Engine& e) { return names(e.outputs()); })
        .def("evaluate", &evaluate_dict, py::arg("inputs"),
             "evaluate(inputs: dict[str, float]) -> dict[str, float]: every input by name; outputs by name.")
        .def("evaluate", &evaluate_row, py::arg("inputs"),
             "evaluate(inputs: sequence of float) -> numpy.ndarray: one row in input order; outputs in output order.")
        .def("evaluate_batch", &evaluate_batch, py::arg("inputs"), py::arg("threads") = 0U,
             R"doc(evaluate_batch(inputs: ndarray[n, k], threads: int = 0) -> ndarray[n, m]

Evaluates every row (k inputs in input order) on THREADS threads (0: all cores), equal to
evaluate() row by row bit for bit. A C-contiguous float64 array is read in place, without a
copy; anything else is converted once. The GIL is released while it runs.)doc")
        .def_property_readonly("batch_path", &fuzzy::Engine::batch_path,
                               "How evaluate_batch() runs it: 'vector, Sugeno grid', 'vector, piecewise-linear "
                               "Mamdani' (several rows per vector instruction) or 'row by row'.")
        .def("explain", &explain, py::arg("inputs"),
             "explain(inputs: dict or sequence) -> dict with 'inputs', 'fired' (block, rule, text, activation, "
             "contributions: output, term, value, share) and 'outputs'.")
        .def("to_text", [](const fuzzy::Engine& e, const std::string& format) { return fuzzy::write_any(e, format); },
             py::arg("format"), "The engine as text in FORMAT (json, fll, fcl, fis, fis-fuzzylite).")
        .def("to_json", &fuzzy::to_json, "The engine in the project's JSON format.")
        .def("to_fll", [](const fuzzy::Engine& e) { return fuzzy::write_any(e, "fll"); }, "The engine in fuzzylite's FLL.")
        .def("to_fcl", [](const fuzzy::Engine& e) { return fuzzy::write_any(e, "fcl"); }, "The engine in IEC 61131-7 FCL.")
        .def("to_fis", [](const fuzzy::Engine& e, bool fuzzylite) {
            return fuzzy::write_any(e, fuzzylite ? "fis-fuzzylite" : "fis");
        }, py::arg("fuzzylite") = false, "The engine in MATLAB's FIS (fuzzylite=True: fuzzylite's dialect).")
        .def(py::pickle(
            [](const fuzzy::Engine& e) { return py::make_tuple(fuzzy::to_json(e), e.source()); },
            [](const py::tuple& state) {
                return fuzzy::load_engine_from_string(state[0].cast<std::string>(), state[1].cast<std::string>());
            }))
        .def("__repr__", [](const fuzzy::Engine& e) {
            return "<fuzzyengine.Engine '" + e.name() + "': " + std::to_string(e.inputs().size()) + " inputs, " +
                   std::to_string(e.outputs().size()) + " outputs, " + std::to_string(e.rule_count()) + " rules>";
        });
}
