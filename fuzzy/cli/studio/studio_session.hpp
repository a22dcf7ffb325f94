#pragma once

// What `fuzzy studio` knows and does, without HTTP: the one rule file, the text it was loaded
// from, the last engine that compiled, and the requests of the page (compile, explain,
// surface, edit, save). Every reply is a status and a JSON body; the server (studio_server.cpp)
// only checks who asks and passes the bodies on.

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzzy/engine.hpp"

namespace fuzzy::cli::studio {

/// An HTTP status and the JSON body answering a request.
struct Reply {
    int status = 200;
    nlohmann::json body;
};

/// One studio session over one rule file. Safe to call from several threads: every request
/// holds the session's lock while it runs.
class Session {
public:
    /// Reads `path` (UsageError when it cannot be read). `input_format` is one of
    /// kInputFormats, empty for "by extension". A file that does not compile still opens:
    /// the page shows the library's message and the text to fix.
    Session(std::filesystem::path path, const std::string& input_format);

    /// GET /api/state: the file's name, format and text as loaded, and its compilation.
    [[nodiscard]] Reply state();
    /// POST /api/compile {text}: compiles the text in the file's format; when it is valid it
    /// becomes the live engine, otherwise the live engine stays and the reply carries the
    /// library's error (ok: false) with its location. With dry_run: true only the verdict,
    /// and the live engine stays.
    [[nodiscard]] Reply compile(const nlohmann::json& request);
    /// POST /api/explain {inputs: [...], picture?}: outputs, fired rules (Engine::explain) and the
    /// rule viewer picture (plot::plot_inference) of the live engine. `picture` says which part:
    /// "all" (the default), "result" (the result row alone), "rules" (the rule rows alone) or
    /// "none" (the reply has no picture).
    [[nodiscard]] Reply explain(const nlohmann::json& request);
    /// POST /api/surface {output, x, y, inputs: [...], grid?}: plot::plot_surface.
    [[nodiscard]] Reply surface(const nlohmann::json& request);
    /// POST /api/edit {text, kind, ...}: a direct edit (a term's parameters, a rule's text, a
    /// new rule) applied to the definition read from `text` and written back in the file's
    /// format by the library's writer. The page edits JSON text itself, keeping its layout.
    [[nodiscard]] Reply edit(const nlohmann::json& request);
    /// POST /api/save {text}: writes a valid engine's text over the file, atomically, with a
    /// FILE~ backup; refused (409, with the file's current text) when the file changed on disk
    /// since it was loaded or last saved.
    [[nodiscard]] Reply save(const nlohmann::json& request);
    /// POST /api/save-as {text, name}: a new file in the same folder with the same extension,
    /// never replacing one; it becomes the session's file.
    [[nodiscard]] Reply save_as(const nlohmann::json& request);
    /// POST /api/reload: the file as it is on disk now becomes the loaded text.
    [[nodiscard]] Reply reload();

private:
    /// An edit's `written` text (the library writer's, from the edited definition) applied to
    /// the user's `text` in place (text_patch.hpp), if that reads back as the same engine.
    [[nodiscard]] std::optional<std::string> in_place(const std::string& text, const std::string& written) const;

    [[nodiscard]] nlohmann::json compile_locked(const std::string& text);
    [[nodiscard]] std::string output_format() const;

    std::mutex mutex_;
    std::filesystem::path path_;
    std::string input_format_;   ///< one of kInputFormats
    std::string loaded_text_;    ///< the file's content when loaded or last saved
    std::optional<Engine> live_;  ///< the last engine that compiled
    long revision_ = 0;          ///< counts the engines that became live
};

/// A request body that is not what the endpoint expects: the server answers 400 with it.
class BadRequest : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace fuzzy::cli::studio
