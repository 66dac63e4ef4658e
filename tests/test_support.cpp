#include "test_support.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cli.hpp"
#include "soda/model_xml.hpp"

namespace soda::test {

namespace fs = std::filesystem;

namespace {

fs::path from_env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return fs::path(v && *v ? v : fallback);
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".xml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

fs::path shared_models_dir() { return from_env("SODA_SHARED_MODELS", SODA_SHARED_MODELS); }
fs::path shared_reference_dir() { return from_env("SODA_SHARED_REFERENCE", SODA_SHARED_REFERENCE); }
fs::path project_models_dir() { return SODA_PROJECT_MODELS; }
bool have_shared_models() { return fs::is_regular_file(shared_models_dir() / "daintywalker.xml"); }

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

model load_or_die(const fs::path& p) {
  auto m = load_model(read_file(p));
  if (!m) throw std::runtime_error(p.string() + ": " + m.error().to_string());
  m->name = p.stem().string();  // many real files say just "model"
  return *m;
}

model shared_model(const std::string& name) { return load_or_die(shared_models_dir() / (name + ".xml")); }
model project_model(const std::string& name) { return load_or_die(project_models_dir() / (name + ".xml")); }

std::vector<std::string> shared_model_names() { return names_in(shared_models_dir()); }
std::vector<std::string> project_model_names() { return names_in(project_models_dir()); }

cli_result sodasumo(std::vector<std::string> args) {
  args.insert(args.begin(), "sodasumo");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

}  // namespace soda::test
