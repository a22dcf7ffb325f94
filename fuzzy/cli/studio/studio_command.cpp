// fuzzy studio FILE [--port N] [--no-browser] [--format F]: serves a page on 127.0.0.1 that
// shows the rule file's variables, rule viewer and surfaces, edits it (validated by the
// library as typed) and saves it back in its own format.
//
// Who may ask: the server binds 127.0.0.1 only, and answers only requests that carry the
// per-run token printed in the URL (a query parameter for the page and its files, the
// X-Fuzzy-Token header for the API, which no cross-site form can set) and whose Host header
// names 127.0.0.1 or localhost at this port, so a web page elsewhere cannot drive it, not even
// through DNS rebinding. It serves the page's own files and the one rule file, nothing else.

#include "studio_command.hpp"

#include <pthread.h>
#include <spawn.h>
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <thread>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "studio_assets.hpp"
#include "studio_session.hpp"

extern char** environ;

namespace fuzzy::cli {
namespace {

using nlohmann::json;

/// The largest request body accepted (413 beyond): a rule file of a few MB with room to spare.
constexpr std::size_t kMaxBodyBytes = std::size_t{8} << 20;

struct StudioOptions {
    std::string path;
    std::string input_format;
    int port = 0;
    bool no_browser = false;
};

std::string random_token() {
    std::random_device device;  // /dev/urandom on Linux
    std::string token;
    for (int i = 0; i < 4; ++i) {
        char part[9];
        std::snprintf(part, sizeof part, "%08x", static_cast<unsigned>(device()));
        token += part;
    }
    return token;
}

// Compares in time independent of where the strings differ, so the token cannot be guessed
// byte by byte from response times.
bool same_secret(std::string_view given, std::string_view expected) {
    unsigned difference = given.size() == expected.size() ? 0U : 1U;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        difference |= static_cast<unsigned char>(i < given.size() ? given[i] : 0) ^
                      static_cast<unsigned char>(expected[i]);
    }
    return difference == 0;
}

void send_json(httplib::Response& response, int status, const json& body) {
    response.status = status;
    // Replacement characters rather than an exception for a file that is not UTF-8. With the
    // charset the type is not one cpp-httplib compresses: it would answer browsers in brotli
    // at its slowest setting, 0.3 s for a rule viewer and 2 s for a surface on this machine,
    // where the page and server share one computer and bytes cost nothing.
    response.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json; charset=utf-8");
}

void refuse(httplib::Response& response, int status, const std::string& message) {
    send_json(response, status, {{"message", message}});
}

// Opens the URL in the desktop's browser, if there is one; the URL is printed either way.
void open_browser(const std::string& url) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    std::string program = "xdg-open";
    std::array<char*, 3> argv{program.data(), const_cast<char*>(url.c_str()), nullptr};  // NOLINT
    if (posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ) != 0) {
        std::cerr << "fuzzy studio: could not start a browser (xdg-open); open the URL yourself\n";
    }
    posix_spawn_file_actions_destroy(&actions);
}

class Server {
public:
    Server(studio::Session& session, std::string token) : session_(session), token_(std::move(token)) {}

    void run(const StudioOptions& options) {
        // SIGINT, SIGTERM (and SIGUSR1, by which the watcher below is woken when the server
        // stops by itself) stop the server cleanly: a thread waits for them. They are blocked
        // before the URL is printed (whoever reads it may signal at once) and in every thread,
        // which inherit the mask from here.
        sigset_t signals;
        sigemptyset(&signals);
        sigaddset(&signals, SIGINT);
        sigaddset(&signals, SIGTERM);
        sigaddset(&signals, SIGUSR1);
        pthread_sigmask(SIG_BLOCK, &signals, nullptr);
        httplib::Server server;
        server.set_payload_max_length(kMaxBodyBytes);
        server.set_keep_alive_max_count(100);
        // Headers and body leave in separate writes; without this, Nagle and delayed ACK hold
        // every reply for 40 ms.
        server.set_tcp_nodelay(true);
        server.set_default_headers({{"Cache-Control", "no-store"},
                                    {"X-Content-Type-Options", "nosniff"},
                                    {"Referrer-Policy", "no-referrer"},
                                    {"X-Frame-Options", "DENY"},
                                    {"Content-Security-Policy",
                                     "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data:; "
                                     "frame-ancestors 'none'; form-action 'none'; base-uri 'none'"}});
        const int port = options.port == 0 ? server.bind_to_any_port("127.0.0.1")
                                           : (server.bind_to_port("127.0.0.1", options.port) ? options.port : -1);
        if (port <= 0) {
            throw UsageError(cat({"cannot listen on 127.0.0.1:", std::to_string(options.port),
                                  " (in use? try another --port, or 0 for any free one)"}));
        }
        const std::string where = std::to_string(port);
        hosts_ = {"127.0.0.1:" + where, "localhost:" + where};
        origins_ = {"http://127.0.0.1:" + where, "http://localhost:" + where};

        server.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
            return admitted(request, response) ? httplib::Server::HandlerResponse::Unhandled
                                               : httplib::Server::HandlerResponse::Handled;
        });
        server.set_error_handler([](const httplib::Request&, httplib::Response& response) {
            if (response.body.empty()) {
                refuse(response, response.status,
                       response.status == 413 ? "request body too large" : "no such resource or method");
            }
        });
        for (const studio::Asset& asset : studio::web_assets()) {
            const std::string path = asset.path == "/index.html" ? "/" : std::string(asset.path);
            server.Get(path, [this, &asset](const httplib::Request&, httplib::Response& response) {
                std::string body(asset.body);
                // The page reads the token from a <meta> tag and asks for its files with it.
                for (std::size_t at = body.find("__TOKEN__"); at != std::string::npos; at = body.find("__TOKEN__", at)) {
                    body.replace(at, 9, token_);
                }
                response.set_content(body, std::string(asset.content_type));
            });
        }
        server.Get("/api/state", [this](const httplib::Request&, httplib::Response& response) {
            answer(response, [this] { return session_.state(); });
        });
        post(server, "/api/compile", &studio::Session::compile);
        post(server, "/api/explain", &studio::Session::explain);
        post(server, "/api/surface", &studio::Session::surface);
        post(server, "/api/edit", &studio::Session::edit);
        post(server, "/api/save", &studio::Session::save);
        post(server, "/api/save-as", &studio::Session::save_as);
        server.Post("/api/reload", [this](const httplib::Request&, httplib::Response& response) {
            answer(response, [this] { return session_.reload(); });
        });

        const std::string url = cat({"http://127.0.0.1:", where, "/?token=", token_});
        std::cout << "fuzzy studio: serving " << options.path << " at " << url << " (Ctrl-C to stop)" << std::endl;
        if (!options.no_browser) open_browser(url);

        std::atomic<bool> listen_returned{false};
        std::thread watcher([&server, &listen_returned, signals] {
            int received = 0;
            sigwait(&signals, &received);
            // cpp-httplib's stop() does nothing until listen_after_bind() has begun: a signal
            // sent as soon as the URL is printed was lost that way, and the server ran on.
            while (!listen_returned && !server.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            server.stop();
        });
        const bool listened = server.listen_after_bind();
        listen_returned = true;
        pthread_kill(watcher.native_handle(), SIGUSR1);  // wakes the watcher if the server stopped first
        watcher.join();
        if (!listened && server.is_running()) throw UsageError("the server stopped unexpectedly");
    }

private:
    bool admitted(const httplib::Request& request, httplib::Response& response) const {
        const std::string host = request.get_header_value("Host");
        if (host != hosts_[0] && host != hosts_[1]) {
            refuse(response, 403, "Host must be " + hosts_[0] + " or " + hosts_[1]);
            return false;
        }
        if (request.has_header("Origin")) {
            const std::string origin = request.get_header_value("Origin");
            if (origin != origins_[0] && origin != origins_[1]) {
                refuse(response, 403, "requests from other origins are refused");
                return false;
            }
        }
        const bool api = request.path.starts_with("/api/");
        const std::string token = api ? request.get_header_value("X-Fuzzy-Token") : request.get_param_value("token");
        if (!same_secret(token, token_)) {
            refuse(response, 403, api ? "missing or wrong X-Fuzzy-Token header" : "missing or wrong token in the URL");
            return false;
        }
        return true;
    }

    template <class Handler>
    static void answer(httplib::Response& response, Handler handler) {
        try {
            const studio::Reply reply = handler();
            send_json(response, reply.status, reply.body);
        } catch (const studio::BadRequest& error) {
            refuse(response, 400, error.what());
        } catch (const UsageError& error) {
            refuse(response, 500, error.message());  // the file system refused (a save)
        } catch (const std::exception& error) {
            refuse(response, 500, cat({"internal error: ", error.what()}));
        }
    }

    void post(httplib::Server& server, const char* path, studio::Reply (studio::Session::*method)(const json&)) {
        server.Post(path, [this, method](const httplib::Request& request, httplib::Response& response) {
            const json body = json::parse(request.body, nullptr, false);
            if (body.is_discarded() || !body.is_object()) {
                refuse(response, 400, "the request body must be a JSON object");
                return;
            }
            answer(response, [&] { return (session_.*method)(body); });
        });
    }

    studio::Session& session_;
    std::string token_;
    std::array<std::string, 2> hosts_;
    std::array<std::string, 2> origins_;
};

}  // namespace

Command add_studio_command(CLI::App& parent) {
    auto options = std::make_shared<StudioOptions>();
    CLI::App* command = parent.add_subcommand(
        "studio", "Open a rule file in the browser: variables, rule viewer, surfaces, editing, saving");
    command->add_option("file", options->path, "Rule file (JSON, FLL, FCL or FIS)")->type_name("FILE")->required();
    command->add_option("--port", options->port, "Port on 127.0.0.1 (default 0: any free port)")
        ->type_name("N")
        ->check(CLI::Range(0, 65535));
    command->add_flag("--no-browser", options->no_browser, "Only print the URL; do not open a browser");
    add_format_option(*command, options->input_format);
    return {command, [options] {
                studio::Session session(options->path, options->input_format);
                Server server(session, random_token());
                server.run(*options);
            }};
}

}  // namespace fuzzy::cli
