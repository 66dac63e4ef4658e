// Shared helpers for the tests: locating model folders and loading models.
// Real models live in ../shared/models (SODA_SHARED_MODELS, or the environment
// variable of the same name); tests that need them skip when it is absent.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "soda/model.hpp"
#include "soda/vector_kernels.hpp"

namespace soda::test {

std::filesystem::path shared_models_dir();
std::filesystem::path shared_reference_dir();
std::filesystem::path project_models_dir();
bool have_shared_models();

std::string read_file(const std::filesystem::path& p);
// Loads a model named after its file, or throws.
model load_or_die(const std::filesystem::path& p);
model shared_model(const std::string& name);  // "daintywalker" -> ../shared/models/daintywalker.xml
model project_model(const std::string& name);

// The CLI in-process, as `sodasumo ARGS...` would run.
struct cli_result {
  int code = 0;
  std::string out, err;
};
cli_result sodasumo(std::vector<std::string> args);

// Runs the engine with kernel set `k` until the end of the scope, then puts
// the default back, however the test ends.
struct scoped_vector_kernels {
  explicit scoped_vector_kernels(vector_kernels k) { use_vector_kernels(k); }
  ~scoped_vector_kernels() { use_vector_kernels(vector_kernels::widest); }
  scoped_vector_kernels(const scoped_vector_kernels&) = delete;
  scoped_vector_kernels& operator=(const scoped_vector_kernels&) = delete;
};

// The 14 real models, by name, sorted.
std::vector<std::string> shared_model_names();
std::vector<std::string> project_model_names();

}  // namespace soda::test

#define SODA_REQUIRE_SHARED_MODELS()                                                   \
  do {                                                                                 \
    if (!::soda::test::have_shared_models())                                           \
      GTEST_SKIP() << "no real models at " << ::soda::test::shared_models_dir();      \
  } while (0)
