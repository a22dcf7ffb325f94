#include "text_patch.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstddef>
#include <vector>

namespace fuzzy::cli::studio {
namespace {

struct Line {
    std::string_view text;  // without its line break
    std::string_view indent;
    std::string_view content;  // after the indent, before the trailing comment and its blanks
    std::string_view rest;     // from the blanks before the trailing comment to the end
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Where a comment that may follow the content starts. FIS comments are whole lines only.
std::size_t comment_start(std::string_view text, std::string_view format) {
    if (format == "fll") return text.find('#');
    if (format == "fcl") return std::min(text.find("//"), text.find("(*"));
    return std::string_view::npos;
}

Line split_line(std::string_view text, std::string_view format) {
    Line line{text, {}, {}, {}};
    std::size_t begin = 0;
    while (begin < text.size() && is_blank(text[begin])) ++begin;
    line.indent = text.substr(0, begin);
    std::size_t end = std::min(text.size(), comment_start(text, format));
    if (end < begin) end = begin;
    while (end > begin && is_blank(text[end - 1])) --end;
    line.content = text.substr(begin, end - begin);
    line.rest = text.substr(end);
    return line;
}

// Lines with their breaks kept apart, so that the result keeps the file's "\n" or "\r\n".
std::vector<std::string_view> lines_of(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) {
            lines.push_back(text.substr(start));
            break;
        }
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

bool is_punctuation(char c) {
    switch (c) {
        case ',': case ';': case ':': case '(': case ')': case '[': case ']': case '=': case '\'': case '"':
            return true;
        default:
            return false;
    }
}

// Words, numbers and punctuation of a line, each a view into it.
std::vector<std::string_view> tokens_of(std::string_view s) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (true) {
        while (i < s.size() && is_blank(s[i])) ++i;
        if (i >= s.size()) return tokens;
        const std::size_t start = i;
        if (is_punctuation(s[i])) {
            ++i;
        } else {
            while (i < s.size() && !is_blank(s[i]) && !is_punctuation(s[i])) ++i;
        }
        tokens.push_back(s.substr(start, i - start));
    }
}

bool number(std::string_view token, double& value) {
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    return error == std::errc() && end == token.data() + token.size();
}

// A word equal, or a number of equal value ("1.000" is "1"). FCL's keywords are
// case-insensitive ("IF" is the writer's "if").
bool same_token(std::string_view x, std::string_view y, bool ignore_case) {
    double u = 0, v = 0;
    if (number(x, u) && number(y, v)) return u == v;
    if (!ignore_case) return x == y;
    return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
           });
}

// Two lines say the same when their tokens do. A statement's closing ';' is left out: FCL as
// fuzzylite writes it ends a rule at the line's end, where the library's writer puts a ';'.
bool same_meaning(std::string_view a, std::string_view b, bool ignore_case) {
    const auto statement = [](std::string_view line) {
        std::vector<std::string_view> tokens = tokens_of(line);
        if (!tokens.empty() && tokens.back() == ";") tokens.pop_back();
        return tokens;
    };
    const std::vector<std::string_view> x = statement(a);
    const std::vector<std::string_view> y = statement(b);
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!same_token(x[i], y[i], ignore_case)) return false;
    }
    return true;
}

// The user's line content with the tokens that the edit changed (`before` -> `after`, both
// meaning `user`) replaced and everything else as typed: spacing, alignment, "1.000"; the
// writer's whole line when the edit changed the number of tokens (a rule's text).
std::string edited_content(std::string_view user, std::string_view before, std::string_view after) {
    const std::vector<std::string_view> u = tokens_of(user);
    const std::vector<std::string_view> b = tokens_of(before);
    const std::vector<std::string_view> a = tokens_of(after);
    if (u.size() != a.size() || b.size() != a.size()) return std::string(after);
    std::string result;
    std::size_t copied = 0;  // offset in `user` up to which the text is in `result`
    for (std::size_t i = 0; i < u.size(); ++i) {
        if (same_token(b[i], a[i], false)) continue;
        const auto offset = static_cast<std::size_t>(u[i].data() - user.data());
        result += user.substr(copied, offset - copied);
        result += a[i];
        copied = offset + u[i].size();
    }
    result += user.substr(copied);
    return result;
}

// Index in `lines` of the k-th line (0-based) meaning `wanted`, if exactly `count` lines mean it.
std::optional<std::size_t> kth_equal(const std::vector<Line>& lines, std::string_view wanted, std::size_t k,
                                     std::size_t count, bool ignore_case) {
    std::optional<std::size_t> found;
    std::size_t seen = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].content.empty() || !same_meaning(lines[i].content, wanted, ignore_case)) continue;
        if (seen == k) found = i;
        ++seen;
    }
    if (seen != count) return std::nullopt;
    return found;
}

std::size_t occurrence(const std::vector<Line>& lines, std::size_t index, std::size_t& count, bool ignore_case) {
    std::size_t before = 0;
    count = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (!same_meaning(lines[i].content, lines[index].content, ignore_case)) continue;
        if (i < index) ++before;
        ++count;
    }
    return before;
}

std::vector<Line> split_all(std::string_view text, std::string_view format) {
    std::vector<Line> lines;
    for (const std::string_view line : lines_of(text)) lines.push_back(split_line(line, format));
    return lines;
}

}  // namespace

std::optional<std::string> patch_in_place(std::string_view original, std::string_view written_before,
                                          std::string_view written_after, std::string_view format) {
    const bool ignore_case = format == "fcl";
    const std::vector<Line> user = split_all(original, format);
    const std::vector<Line> before = split_all(written_before, format);
    const std::vector<Line> after = split_all(written_after, format);

    // The user's line that the writer's line `index` of `before` stands for.
    const auto place = [&](std::size_t index) -> std::optional<std::size_t> {
        if (before[index].content.empty()) return std::nullopt;
        std::size_t count = 0;
        const std::size_t k = occurrence(before, index, count, ignore_case);
        return kth_equal(user, before[index].content, k, count, ignore_case);
    };

    // The writer's two texts differ by lines replaced one for one (a term, a rule, FIS's
    // NumRules) and lines inserted (a new rule); anything else is not an edit this handles.
    struct Change {
        std::size_t user_line;
        bool insert;  // after user_line; else replace it
        std::string content;
    };
    std::vector<Change> changes;
    const std::size_t nb = before.size(), na = after.size();
    const auto in_step = [&](std::size_t i, std::size_t j) {
        return (i == nb && j == na) || (i < nb && j < na && before[i].text == after[j].text);
    };
    std::size_t i = 0, j = 0;
    while (i < nb || j < na) {
        if (i < nb && j < na && before[i].text == after[j].text) {
            ++i, ++j;
        } else if (i < nb && j < na && in_step(i + 1, j + 1)) {
            const std::optional<std::size_t> target = place(i);
            if (!target) return std::nullopt;
            const Line& old = user[*target];
            changes.push_back({*target, false,
                               std::string(old.indent) +
                                   edited_content(old.content, before[i].content, after[j].content) +
                                   std::string(old.rest)});
            ++i, ++j;
        } else if (j < na && i > 0 && in_step(i, j + 1)) {
            const std::optional<std::size_t> target = place(i - 1);
            if (!target) return std::nullopt;
            changes.push_back({*target, true, std::string(user[*target].indent) + std::string(after[j].content)});
            ++j;
        } else {
            return std::nullopt;
        }
    }
    std::stable_sort(changes.begin(), changes.end(),
                     [](const Change& x, const Change& y) { return x.user_line < y.user_line; });

    // Line breaks as the user's file has them: "\r\n" stays (the '\r' is in a line's `rest`).
    const std::string_view cr = !user.empty() && user.front().text.ends_with('\r') ? "\r" : "";
    const bool final_break = original.ends_with('\n');
    std::string result;
    std::size_t next = 0;
    for (std::size_t u = 0; u < user.size(); ++u) {
        std::string line(user[u].text);
        std::vector<std::string> inserted;
        for (; next < changes.size() && changes[next].user_line == u; ++next) {
            if (changes[next].insert) {
                inserted.push_back(changes[next].content);
            } else {
                line = changes[next].content;
            }
        }
        result += line;
        const bool break_after = u + 1 < user.size() || final_break;
        if (inserted.empty()) {
            if (break_after) result += '\n';
            continue;
        }
        // A line inserted after a last line without a break gives that line one.
        if (!break_after && !line.ends_with('\r')) result += cr;
        result += '\n';
        for (std::size_t k = 0; k < inserted.size(); ++k) {
            result += inserted[k];
            if (k + 1 < inserted.size() || break_after) {
                result += cr;
                result += '\n';
            }
        }
    }
    return result;
}

}  // namespace fuzzy::cli::studio
