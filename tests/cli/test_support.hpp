#pragma once

// Helpers for tests that run programs: files under the build tree, and a subprocess runner
// that captures status, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fuzzy::test {

/// A fresh path in the build tree's scratch directory. The pid keeps test processes that
/// ctest runs in parallel apart; the counter keeps the files of one test apart.
inline std::filesystem::path temp_path(const std::string& stem, const std::string& extension) {
    static std::atomic<int> counter{0};
    std::filesystem::path dir = FUZZY_TEST_TMP_DIR;
    std::filesystem::create_directories(dir);
    std::string name = stem;
    name.append("_").append(std::to_string(::getpid())).append("_");
    name.append(std::to_string(counter++)).append(extension);
    return dir / name;
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << text;
    if (!file) throw std::runtime_error("cannot write " + path.string());
}

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

/// Single-quotes a word for /bin/sh.
inline std::string shell_quote(const std::string& word) {
    std::string quoted = "'";
    for (const char c : word) {
        if (c == '\'') {
            quoted += "'\\''";
        } else {
            quoted += c;
        }
    }
    return quoted + "'";
}

struct RunResult {
    int status = -1;  ///< exit status, or -1 when the process did not exit normally
    std::string out;
    std::string err;
};

/// Runs `program args...` with `stdin_text` on its standard input.
inline RunResult run(const std::string& program, const std::vector<std::string>& args,
                     const std::string& stdin_text = "") {
    const std::filesystem::path in = temp_path("stdin", ".txt");
    const std::filesystem::path out = temp_path("stdout", ".txt");
    const std::filesystem::path err = temp_path("stderr", ".txt");
    write_file(in, stdin_text);
    std::string command = shell_quote(program);
    for (const std::string& arg : args) command.append(" ").append(shell_quote(arg));
    command.append(" <").append(shell_quote(in.string()));
    command.append(" >").append(shell_quote(out.string()));
    command.append(" 2>").append(shell_quote(err.string()));
    const int raw = std::system(command.c_str());
    RunResult result;
    result.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    std::filesystem::remove(in);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return result;
}

/// The lines of `text`, without their line breaks.
inline std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);) lines.push_back(line);
    return lines;
}

/// Whitespace-separated fields of one line.
inline std::vector<std::string> fields_of(const std::string& line) {
    std::vector<std::string> fields;
    std::istringstream stream(line);
    for (std::string field; stream >> field;) fields.push_back(field);
    return fields;
}

}  // namespace fuzzy::test
