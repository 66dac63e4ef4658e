// The file is written to a temporary sibling and renamed over the old one, so
// a crash or a full disk never leaves a half-written file that would lose the
// other servers' tokens. The temporary is opened with O_EXCL and mode 0600, so
// the token is never readable by others, not even for a moment.
#include "credentials.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "files.hpp"

namespace soda::cli {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path) {
  throw cli_error(io_error, "cannot " + what + " '" + path.string() + "': " + std::strerror(errno) + ".");
}

[[noreturn]] void malformed(const std::filesystem::path& path) {
  throw cli_error(io_error, "'" + path.string() + "' is not a sodasumo credentials file; fix or remove it.");
}

// The whole document, or an empty one when the file does not exist yet.
nlohmann::json read_document(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    if (errno == ENOENT) return nlohmann::json::object();
    fail("read", file);
  }
  std::ostringstream text;
  text << in.rdbuf();
  auto doc = nlohmann::json::parse(text.str(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) malformed(file);
  if (doc.contains("servers") && !doc["servers"].is_object()) malformed(file);
  return doc;
}

void make_private_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (dir.has_parent_path()) std::filesystem::create_directories(dir.parent_path(), ec);
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) fail("create the folder", dir);
}

}  // namespace

std::filesystem::path credentials_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  // The XDG spec says a relative value is to be ignored.
  if (xdg && xdg[0] == '/') return std::filesystem::path(xdg) / "sodasumo" / "credentials.json";
  const char* home = std::getenv("HOME");
  if (home && home[0] != '\0') return std::filesystem::path(home) / ".config" / "sodasumo" / "credentials.json";
  throw cli_error(io_error, "cannot find where to keep the token: neither XDG_CONFIG_HOME nor HOME is set.");
}

std::optional<stored_account> load_account(const std::filesystem::path& file, const std::string& server) {
  const auto doc = read_document(file);
  const auto servers = doc.find("servers");
  if (servers == doc.end()) return std::nullopt;
  const auto entry = servers->find(server);
  if (entry == servers->end()) return std::nullopt;
  if (!entry->is_object() || !entry->contains("token") || !(*entry)["token"].is_string()) malformed(file);
  stored_account a;
  a.token = (*entry)["token"].get<std::string>();
  a.name = entry->value("name", std::string());
  a.id = entry->value("id", std::int64_t{0});
  return a;
}

void store_account(const std::filesystem::path& file, const std::string& server, const stored_account& account) {
  auto doc = read_document(file);
  doc["servers"][server] = {{"token", account.token}, {"name", account.name}, {"id", account.id}};
  const std::string text = doc.dump(2) + "\n";

  make_private_folder(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  ::unlink(tmp.c_str());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) fail("write", tmp);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      errno = saved;
      fail("write", tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (!synced || !closed) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    errno = saved;
    fail("write", tmp);
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int saved = errno;
    ::unlink(tmp.c_str());
    errno = saved;
    fail("replace", file);
  }
}

}  // namespace soda::cli
