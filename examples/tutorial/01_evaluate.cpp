// Loads a rule file and prints the heater power for one temperature:
//   evaluate heater.json 8
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include <fuzzy/io/json_loader.hpp>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: evaluate RULES.json TEMPERATURE\n");
        return 2;
    }
    try {
        const fuzzy::Engine engine = fuzzy::load_engine(argv[1]);
        const std::vector<double> inputs{std::atof(argv[2])};
        const std::vector<double> outputs = engine.evaluate(inputs);
        std::printf("power = %.2f %%\n", outputs[0]);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
}
