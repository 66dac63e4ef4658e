// File access for the CLI, with errors phrased for people.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "soda/model.hpp"

namespace soda::cli {

// Thrown with a one-sentence message; carries the exit code to use.
struct cli_error : std::runtime_error {
  cli_error(int code_, const std::string& message) : std::runtime_error(message), code(code_) {}
  int code;
};

std::string read_text(const std::string& path);
std::vector<std::uint8_t> read_bytes(const std::string& path);
void write_bytes(const std::string& path, const void* data, std::size_t size);

// Loads a model or throws cli_error naming the file and the located problem.
// The model is named after the file's stem: many SodaConstructor files carry
// only a default name such as "model", and people know their files by name.
model load_model_file(const std::string& path);

}  // namespace soda::cli
