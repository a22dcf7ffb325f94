// Loads a rule file and prints the heater power for one room and one outside temperature:
//   evaluate heater.json 8 5
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include <fuzzy/io/json_loader.hpp>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: evaluate RULES.json TEMPERATURE OUTSIDE\n");
        return 2;
    }
    try {
        const fuzzy::Engine engine = fuzzy::load_engine(argv[1]);
        // One value per input, in the order the rule file lists them.
        const std::vector<double> inputs{std::atof(argv[2]), std::atof(argv[3])};
        const std::vector<double> outputs = engine.evaluate(inputs);
        std::printf("power = %.2f %%\n", outputs[0]);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
}
