# sodasumo-server: the tournament server. All of it lives in sodasumo_server_lib
# so the tests run it in-process; main.cpp only parses flags and runs the app.

# soda_migration_entries(OUT FOLDER LABEL): FOLDER/NNNN_name.sql as the C++
# initialisers of a migration list, compiled in so a binary always carries its schema.
function(soda_migration_entries out folder label)
  file(GLOB files CONFIGURE_DEPENDS "${folder}/*.sql")
  list(SORT files)
  set(entries "")
  foreach(file IN LISTS files)
    get_filename_component(name "${file}" NAME)
    string(REGEX MATCH "^([0-9]+)_" _ "${name}")
    if(NOT CMAKE_MATCH_1)
      message(FATAL_ERROR "migration ${label}${name} does not start with a number")
    endif()
    math(EXPR version "${CMAKE_MATCH_1}")
    file(READ "${file}" sql)
    string(APPEND entries "    {${version}, \"${name}\", R\"soda_sql(${sql})soda_sql\"},\n")
  endforeach()
  set(${out} "${entries}" PARENT_SCOPE)
endfunction()

soda_migration_entries(SODA_MIGRATION_ENTRIES "${CMAKE_SOURCE_DIR}/migrations" "")
configure_file(src/storage/migrations.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/migrations.cpp" @ONLY)

# docs/openapi.yaml, compiled in and served at GET /api/openapi.yaml.
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${CMAKE_SOURCE_DIR}/docs/openapi.yaml
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/src/openapi_document.cpp.in
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_openapi.cmake
  DEPENDS "${CMAKE_SOURCE_DIR}/docs/openapi.yaml" src/openapi_document.cpp.in
          "${CMAKE_SOURCE_DIR}/cmake/embed_openapi.cmake"
  COMMENT "Embedding docs/openapi.yaml")

add_library(sodasumo_server_lib STATIC
  "${CMAKE_CURRENT_BINARY_DIR}/migrations.cpp"
  "${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp"
  src/app.cpp
  src/fd_limit.cpp
  src/config.cpp
  src/json_views.cpp
  src/metrics.cpp
  src/tokens.cpp
  src/rating/rating_fit.cpp
  src/storage/database.cpp
  src/storage/sql/sqlite_connection.cpp
  src/storage/sql_functions.cpp
  src/storage/kinds.cpp
  src/storage/accounts.cpp
  src/storage/models.cpp
  src/storage/node_lock.cpp
  src/storage/bouts.cpp
  src/storage/pairings.cpp
  src/storage/leagues.cpp
  src/ladder/matchmaker.cpp
  src/ladder/ladder_cache.cpp
  src/ladder/ladder_service.cpp
  src/ladder/match_completion.cpp
  src/leagues/round_robin.cpp
  src/leagues/standings.cpp
  src/utc_time.cpp
  src/leagues/league_scheduler.cpp
  src/leagues/season_machine.cpp
  src/events/events.cpp
  src/events/postgres_relay.cpp
  src/events/bout_wire.cpp
  src/events/bus.cpp
  src/bouts/model_cache.cpp
  src/bouts/bout_runner.cpp
  src/bouts/lease_keeper.cpp
  src/bouts/worker_pool.cpp
  src/bouts/replay_cache.cpp
  src/bouts/replay_queue.cpp
  src/bouts/replay_service.cpp
  src/bouts/sandbox_bouts.cpp
  src/bouts/sandbox.cpp
  src/http/response.cpp
  src/http/handler_guard.cpp
  src/http/router.cpp
  src/http/request_parsing.cpp
  src/http/api.cpp
  src/http/api_accounts.cpp
  src/http/api_models.cpp
  src/http/api_ladder.cpp
  src/http/api_bouts.cpp
  src/http/api_leagues.cpp
  src/http/api_ops.cpp
  src/http/api_import.cpp
  src/import/address_policy.cpp
  src/import/content_check.cpp
  src/import/import_refusal.cpp
  src/import/import_service.cpp
  src/import/import_url.cpp
  src/http/api_editor.cpp
  src/http/api_evaluate.cpp
  src/http/api_live.cpp
  src/http/websocket_session.cpp
  src/live/frame_tape.cpp
  src/live/broadcast.cpp
  src/live/viewer_group.cpp
  src/live/tv_channel.cpp
  src/live/live_service.cpp
  src/http/http_session.cpp
  src/http/listener.cpp
  src/http/rate_limiter.cpp
  src/http/connection_limiter.cpp
  src/http/edge_limits.cpp
)
target_include_directories(sodasumo_server_lib PUBLIC src)
target_link_libraries(sodasumo_server_lib
  PUBLIC soda_common Boost::headers Boost::url SQLiteCpp nlohmann_json::nlohmann_json
         spdlog::spdlog CLI11::CLI11 Threads::Threads OpenSSL::SSL OpenSSL::Crypto
  PRIVATE soda_warnings)
target_compile_definitions(sodasumo_server_lib PUBLIC BOOST_ASIO_NO_DEPRECATED)
# Beast, Asio and nlohmann::json dominate the compile time of every server file.
target_precompile_headers(sodasumo_server_lib PRIVATE
  <boost/asio.hpp> <boost/beast/core.hpp> <boost/beast/http.hpp> <boost/beast/websocket.hpp>
  <nlohmann/json.hpp>
  <spdlog/spdlog.h>)

add_executable(sodasumo-server main.cpp)
target_link_libraries(sodasumo-server PRIVATE sodasumo_server_lib soda_warnings)

# The PostgreSQL backend (issue 16): libpq behind the SQL seam, its pool and
# listener, and migrations/postgresql/NNNN_name.sql compiled in as their own list.
find_package(PostgreSQL REQUIRED)
soda_migration_entries(SODA_PG_MIGRATION_ENTRIES "${CMAKE_SOURCE_DIR}/migrations/postgresql"
                       "postgresql/")
configure_file(src/storage/postgres/migrations.cpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/postgres_migrations.cpp" @ONLY)
target_sources(sodasumo_server_lib PRIVATE
  "${CMAKE_CURRENT_BINARY_DIR}/postgres_migrations.cpp"
  src/storage/postgres/migrations.cpp
  src/storage/sql/postgres_placeholders.cpp
  src/storage/sql/postgres_connection.cpp
  src/storage/sql/postgres_pool.cpp
  src/storage/sql/postgres_listener.cpp)
# Only the two files that talk to libpq see its headers, so adding the
# backend leaves every other file's compile line (and its cache) as it was.
set_source_files_properties(src/storage/sql/postgres_connection.cpp src/storage/sql/postgres_listener.cpp
  PROPERTIES INCLUDE_DIRECTORIES "${PostgreSQL_INCLUDE_DIRS}")
target_link_libraries(sodasumo_server_lib PRIVATE ${PostgreSQL_LIBRARIES})
