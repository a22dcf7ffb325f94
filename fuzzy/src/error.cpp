#include "fuzzy/error.hpp"

namespace fuzzy {
namespace {

std::string join(const std::string& source, const std::string& location, const std::string& detail) {
    std::string text;
    if (!source.empty()) text += source + ":";
    if (!location.empty()) text += location + ":";
    if (!text.empty()) text += " ";
    return text + detail;
}

}  // namespace

Error::Error(std::string source, std::string location, std::string detail)
    : std::runtime_error(join(source, location, detail)),
      source_(std::move(source)),
      location_(std::move(location)),
      detail_(std::move(detail)) {}

}  // namespace fuzzy
