// Reads a rule file as a definition, edits one rule in code, and compares the two engines:
//   03_edit_a_rule rules/track_keeping.json
// The same edit in the JSON file needs no recompilation; this shows the definition API.
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fuzzy/io/json_loader.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: 03_edit_a_rule track_keeping.json\n");
        return 2;
    }
    try {
        std::ifstream file(argv[1], std::ios::binary);
        std::ostringstream text;
        text << file.rdbuf();
        fuzzy::EngineDefinition definition = fuzzy::read_engine_definition(text.str(), argv[1]);
        const fuzzy::Engine original(definition);

        // Near the track the paper wants a big alpha (B); try a medium one instead.
        std::string& rule = definition.rule_blocks.at(0).rules.at(0);
        std::printf("before: %s\n", rule.c_str());
        rule = "if d is Near then alpha is M and beta is S";
        std::printf("after:  %s\n", rule.c_str());
        const fuzzy::Engine edited(definition);  // throws fuzzy::Error if the rule is wrong

        const std::vector<double> d{1.25};
        const std::vector<double> a = original.evaluate(d);
        const std::vector<double> b = edited.evaluate(d);
        std::printf("d = 1.25: alpha %.6f -> %.6f, beta %.6f -> %.6f\n", a[0], b[0], a[1], b[1]);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
}
