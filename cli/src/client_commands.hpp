// The pieces of the client commands that other commands and the tests use:
// where the server and token come from, how answers become tables, and how an
// error answer becomes the one sentence on stderr. Nothing here talks to the
// network except the functions taking remote_options.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "files.hpp"
#include "http_client.hpp"
#include "ladder_format.hpp"

namespace soda::cli {

inline constexpr const char* default_server = "http://127.0.0.1:8080";

// Filled by CLI11; the environment is read only when a command runs, so that
// registering the commands costs nothing and tests can set it per case.
struct remote_options {
  std::string server;  // --server after the command, else before it, else $SODASUMO_SERVER, else default_server
  std::string token;   // --token, else $SODASUMO_TOKEN, else the credentials file
  bool json = false;
  const std::string* top_server = nullptr;  // context::server
};

// Adds --server and --json to a client command.
void add_server_option(CLI::App* cmd, remote_options& o, context& ctx);
void add_token_option(CLI::App* cmd, remote_options& o);

http::server_url resolve_server(const remote_options& o);

// The token to send, or cli_error(usage) saying how to get one.
std::string resolve_token(const remote_options& o, const http::server_url& server);

// "123" -> 123; anything but a positive decimal integer -> nullopt.
std::optional<std::int64_t> parse_id(const std::string& text);

// `sodasumo bout ID` and `sodasumo replay ID -o FILE` share their command
// names with the offline commands, which hand over to these.
int show_remote_bout(std::int64_t id, const remote_options& o, context& ctx);
int download_replay(std::int64_t id, const std::string& file, const remote_options& o, context& ctx);

// The error for a non-2xx answer: the server's {"error":{"message"}} when it
// sent one, else its status line. 5xx -> server_error, 4xx -> bad_input.
// `subject`, when given, prefixes the sentence ("bad.xml: ...").
cli_error api_error(const http::response& r, const http::server_url& server, const std::string& subject = {});

// Runs a command body, turning a JSON shape we did not expect into one
// sentence (server_error) instead of an abort.
[[noreturn]] void throw_unexpected_answer(const remote_options& o);
template <class F>
int guarded(const remote_options& o, F&& body) {
  try {
    return body();
  } catch (const nlohmann::json::exception&) {
    throw_unexpected_answer(o);
  }
}

// The server's JSON, indented, for --json.
void print_json(context& ctx, const nlohmann::json& j);

// Appends a full stop unless the text already ends a sentence.
std::string sentence(std::string text);

// Text of a field that may be a string, a number or absent ("" then).
std::string text_of(const nlohmann::json& j, const char* key);

struct column {
  std::string title;
  bool right_aligned = false;
};

// Columns padded to their widest cell (counted in UTF-8 code points, since
// names and "±" are not ASCII), two spaces apart, no trailing blanks.
std::string format_table(const std::vector<column>& columns, const std::vector<std::vector<std::string>>& rows);

// The width of a UTF-8 string in code points (what format_table aligns by).
std::size_t display_width(const std::string& s);

// "showing 51-100 of 230; --offset 100 for more\n" for a page of `shown`
// items, or "" when the page holds them all.
std::string page_footer(const nlohmann::json& page, std::size_t shown);

std::string format_models(const nlohmann::json& page);  // GET /api/models
// GET /api/models/{id}; `facts`, when not null, is its GET /api/models/{id}/facts.
std::string format_model(const nlohmann::json& model, const nlohmann::json& facts = nullptr);
std::string format_bout(const nlohmann::json& bout);    // GET /api/bouts/{id}

}  // namespace soda::cli
