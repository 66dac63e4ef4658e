# sodasumo: the command-line tool. All logic lives in sodasumo_cli_lib so the
# tests can drive it in-process; main.cpp only hands over argv.
add_library(sodasumo_cli_lib STATIC
  src/cli.cpp
  src/files.cpp
  src/bout_command.cpp
  src/model_commands.cpp
  src/replay_command.cpp
  src/replay_svg.cpp
  src/http_client.cpp
  src/credentials.cpp
  src/client_commands.cpp
  src/import_command.cpp
  src/ladder_format.cpp
  src/league_commands.cpp
  src/watch_command.cpp
  src/evolve/ga.cpp
  src/evolve/breeder.cpp
  src/evolve/fitness_plot.cpp
  src/evolve/evolve_command.cpp
)
target_include_directories(sodasumo_cli_lib PUBLIC src)
target_link_libraries(sodasumo_cli_lib
  PUBLIC soda_common
  PRIVATE soda_warnings CLI11::CLI11 nlohmann_json::nlohmann_json Boost::url Boost::headers Threads::Threads)

add_executable(sodasumo main.cpp)
target_link_libraries(sodasumo PRIVATE sodasumo_cli_lib soda_warnings)
if(SODA_STATIC_RUNTIME AND NOT SODA_SANITIZE)
  target_link_options(sodasumo PRIVATE -static-libstdc++ -static-libgcc)
  # Position-dependent: the dynamic linker then applies ~200 relocations at
  # start-up instead of ~5,600, and writes (so faults in) fewer of the binary's
  # pages. Fully static is not an option: the client's getaddrinfo needs the
  # shared glibc, and the linker warns about it.
  target_link_options(sodasumo PRIVATE -no-pie)
endif()
