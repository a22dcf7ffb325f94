#pragma once

// A direct edit of an FLL, FCL or FIS file, applied to the user's own text rather than to the
// library writer's: the comments, the layout and the numbers as the user wrote them stay.
//
// The library's writer gives the unedited engine's text (`written_before`) and the edited one's
// (`written_after`); an edit of a term or a rule replaces one line of the writer's text, adding
// a rule inserts one (and FIS's NumRules changes). Each such line is found in the user's text
// by what it says (its words, and its numbers by value, so "1.000" is "1"), counting
// occurrences: the writer and the file list variables, terms and rules in the same order, so the
// k-th equal line of one is the k-th of the other. In a replaced line only the tokens the edit
// changed are replaced when the token count stays (a term's parameters); otherwise (a rule's
// text) the writer's line takes the user's indentation and trailing comment. The caller must
// still read the result back and compare it with the edited engine: this only proposes a text.

#include <optional>
#include <string>
#include <string_view>

namespace fuzzy::cli::studio {

/// The user's `original` text with the changes between `written_before` and `written_after`
/// applied in place; std::nullopt when they are not lines replaced one for one or inserted, or
/// when the place of one in `original` is not certain. `format` is "fll", "fcl" or a "fis..." format (it says
/// what starts a trailing comment).
[[nodiscard]] std::optional<std::string> patch_in_place(std::string_view original, std::string_view written_before,
                                                        std::string_view written_after, std::string_view format);

}  // namespace fuzzy::cli::studio
