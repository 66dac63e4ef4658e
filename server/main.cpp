// sodasumo-server: parses the configuration and runs the app until a signal.
#include <cstdio>
#include <exception>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app.hpp"
#include "config.hpp"

int main(int argc, char** argv) {
  int code = 0;
  auto config = soda::server::parse_config(argc, argv, code);
  if (!config) return code;
  auto logger = spdlog::stderr_color_mt("sodasumo");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(config->log_level));
  try {
    soda::server::app server(std::move(*config));
    return server.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sodasumo-server: %s.\n", e.what());
    return 1;
  }
}
