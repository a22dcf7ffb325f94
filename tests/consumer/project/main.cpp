// Loads a rule file at run time and evaluates it once: the smallest real use of the library.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <fuzzy/fuzzy.hpp>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: consumer RULES.json D\n");
        return 2;
    }
    try {
        const fuzzy::Engine engine = fuzzy::load_engine(argv[1]);
        fuzzy::Workspace workspace = engine.make_workspace();
        const std::vector<double> inputs{std::atof(argv[2])};
        std::vector<double> outputs(engine.outputs().size());
        engine.evaluate(inputs, outputs, workspace);
        std::printf("alpha=%.6f beta=%.6f\n", outputs[engine.output_index("alpha")],
                    outputs[engine.output_index("beta")]);
    } catch (const fuzzy::Error& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 2;
    }
}
