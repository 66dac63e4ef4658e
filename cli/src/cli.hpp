// The sodasumo command line: parses argv, runs one subcommand, and returns the
// process exit code (docs/cli.md). Output goes to `out`, one-sentence errors to
// `err`, so tests can run it in-process.
#pragma once

#include <iosfwd>

namespace soda::cli {

enum exit_code : int {
  ok = 0,
  bad_input = 1,   // a model or replay was refused, or validate found a bad file
  usage = 2,       // the command line itself is wrong
  io_error = 3,    // a file could not be read or written
  server_error = 4,  // the tournament server could not be reached, or failed (5xx)
};

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace soda::cli
