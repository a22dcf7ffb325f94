#include "fuzzy/error.hpp"

namespace fuzzy {
namespace {

std::string join(const std::string& source, const std::string& location, const std::string& detail) {
    std::string text;
    if (!source.empty()) text.append(source).append(":");
    if (!location.empty()) text.append(location).append(":");
    if (!text.empty()) text.append(" ");
    return text.append(detail);
}

}  // namespace

Error::Error(std::string source, std::string location, std::string detail)
    : std::runtime_error(join(source, location, detail)),
      source_(std::move(source)),
      location_(std::move(location)),
      detail_(std::move(detail)) {}

std::string Error::message() const { return join(source_, location_, detail_); }

}  // namespace fuzzy
