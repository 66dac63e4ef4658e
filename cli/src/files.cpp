#include "files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli.hpp"
#include "soda/model_xml.hpp"

namespace soda::cli {

namespace {

[[noreturn]] void io_failure(const std::string& what, const std::string& path) {
  throw cli_error(io_error, "cannot " + what + " '" + path + "': " + std::strerror(errno) + ".");
}

// Straight into the buffer that is returned, with no second copy of the file.
template <class Buffer>
Buffer read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) io_failure("read", path);
  const std::streamoff size = in.tellg();
  if (size < 0) io_failure("read", path);
  Buffer data(static_cast<std::size_t>(size), {});
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(data.data()), size)) io_failure("read", path);
  return data;
}

}  // namespace

std::vector<std::uint8_t> read_bytes(const std::string& path) { return read_whole<std::vector<std::uint8_t>>(path); }

std::string read_text(const std::string& path) { return read_whole<std::string>(path); }

void write_bytes(const std::string& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) io_failure("write", path);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) io_failure("write", path);
}

model load_model_file(const std::string& path) {
  auto m = load_model(read_text(path));
  if (!m) throw cli_error(bad_input, path + ": " + m.error().to_string() + ".");
  m->name = std::filesystem::path(path).stem().string();
  return std::move(*m);
}

}  // namespace soda::cli
