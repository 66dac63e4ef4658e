// Tokens the CLI keeps between runs: one account per server, keyed by the
// server's normalized base URL (http::server_url::base), in
// $XDG_CONFIG_HOME/sodasumo/credentials.json (else ~/.config/sodasumo/...).
// The file is only ever replaced whole, by rename, and is created with mode
// 0600 in a 0700 folder: it holds bearer tokens, which are shown only once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace soda::cli {

struct stored_account {
  std::string token;
  std::string name;
  std::int64_t id = 0;
};

// Throws cli_error(io_error) when neither XDG_CONFIG_HOME nor HOME is set.
std::filesystem::path credentials_path();

// nullopt when the file or the server's entry is absent; cli_error(io_error)
// when the file exists but cannot be read or is not what store_account wrote.
std::optional<stored_account> load_account(const std::filesystem::path& file, const std::string& server);

// Adds or replaces the server's entry, keeping the others.
void store_account(const std::filesystem::path& file, const std::string& server, const stored_account& account);

}  // namespace soda::cli
