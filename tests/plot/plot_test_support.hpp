#pragma once

// Shared by the plot tests: loading the rule files, and checking SVG text as XML.

#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "fuzzy/io/json_loader.hpp"
#include "test_support.hpp"
#include "xml.hpp"

namespace fuzzy::test {

inline Engine rule_file(const std::string& name) { return load_engine(std::string(FUZZY_RULES_DIR) + "/" + name); }

/// Parses `svg` with the tiny reader (and with xmllint when it was found at configure time);
/// fails the test when either rejects it.
inline std::unique_ptr<XmlElement> parse_svg(const std::string& svg) {
    std::unique_ptr<XmlElement> root;
    REQUIRE_NOTHROW(root = parse_xml(svg));
    REQUIRE(root->tag == "svg");
    const std::string xmllint = FUZZY_XMLLINT;
    if (!xmllint.empty()) {
        const std::filesystem::path path = temp_path("lint", ".svg");
        write_file(path, svg);
        const RunResult lint = run(xmllint, {"--noout", path.string()});
        INFO(lint.err);
        CHECK(lint.status == 0);
        std::filesystem::remove(path);
    }
    return root;
}

}  // namespace fuzzy::test
