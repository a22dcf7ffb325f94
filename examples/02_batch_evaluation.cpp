// Evaluates many inputs at once, on two threads, and checks the result against row-by-row
// evaluation:   02_batch_evaluation rules/collision_avoidance.json
#include <cmath>
#include <cstdio>
#include <exception>
#include <span>
#include <vector>

#include <fuzzy/io/json_loader.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: 02_batch_evaluation RULES.json\n");
        return 2;
    }
    try {
        const fuzzy::Engine engine = fuzzy::load_engine(argv[1]);
        const std::size_t n_in = engine.inputs().size();
        const std::size_t n_out = engine.outputs().size();
        // Rows on a deterministic lattice over every input's range, row-major.
        const std::size_t rows = 10000;
        std::vector<double> inputs(rows * n_in);
        for (std::size_t r = 0; r < rows; ++r) {
            for (std::size_t i = 0; i < n_in; ++i) {
                const fuzzy::Range range = engine.inputs()[i].range;
                const double t = static_cast<double>((r * (7 + 4 * i)) % 101) / 100.0;
                inputs[r * n_in + i] = range.min + t * (range.max - range.min);
            }
        }
        std::vector<double> batch(rows * n_out);
        engine.evaluate_batch(inputs, batch, 2);

        // The same rows one at a time, with one reused workspace (no allocation per call).
        fuzzy::Workspace workspace = engine.make_workspace();
        std::vector<double> one(n_out);
        std::size_t equal = 0;
        for (std::size_t r = 0; r < rows; ++r) {
            engine.evaluate(std::span(inputs).subspan(r * n_in, n_in), one, workspace);
            bool same = true;
            for (std::size_t o = 0; o < n_out; ++o) {
                const double a = one[o];
                const double b = batch[r * n_out + o];
                same = same && (a == b || (std::isnan(a) && std::isnan(b)));
            }
            equal += same ? 1 : 0;
        }
        std::printf("%zu rows of %zu inputs on 2 threads; equal to row-by-row evaluation: %s\n", rows, n_in,
                    equal == rows ? "yes" : "no");
        return equal == rows ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
}
