// `sodasumo evolve --breeder CMD`: a program of the user's own breeds each
// generation (protocol in docs/evolve.md).
//
// Per generation the CLI writes the scored population as JSON lines to a file,
// runs CMD through /bin/sh with that file on stdin, and reads CMD's stdout: one
// JSON line {"xml": "..."} per child, exactly as many as the population. A
// child the loader refuses, a wrong count, or a non-zero exit stops the run
// with one sentence naming the child or the exit status.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "evolve/ga.hpp"
#include "soda/model.hpp"

namespace soda::evolve {

// The JSON lines CMD reads: a header, one line per individual, an end line.
std::string breeder_input(const generation_report& report, std::uint64_t seed, const ga_settings& s);

// Parses CMD's output into `expected` models; throws cli_error(bad_input).
std::vector<model> parse_breeder_output(const std::string& text, std::size_t expected, int generation);

// Runs CMD for one generation with files in `work_dir`.
std::vector<model> run_breeder(const std::string& command, const std::filesystem::path& work_dir,
                               const generation_report& report, std::uint64_t seed, const ga_settings& s);

}  // namespace soda::evolve
