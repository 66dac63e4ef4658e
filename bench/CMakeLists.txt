# soda_bench: Google Benchmark timings of the classic engine. Results and the
# commands that produced them are in docs/benchmarks.md; build in Release.
add_executable(soda_bench soda_bench.cpp)
target_link_libraries(soda_bench PRIVATE soda_common soda_warnings benchmark::benchmark)
# Both folders can be overridden at run time with the environment variables of
# the same names, so a Release build can be pointed at another checkout.
target_compile_definitions(soda_bench PRIVATE
  SODA_SHARED_MODELS="${SODA_SHARED_MODELS}"
  SODA_PROJECT_MODELS="${CMAKE_SOURCE_DIR}/models")

# ladder_bench: the ladder's refit (server/src/rating/rating_fit), docs/ladder.md.
if(SODA_BUILD_SERVER)
  add_executable(ladder_bench ladder_bench.cpp)
  target_link_libraries(ladder_bench PRIVATE sodasumo_server_lib soda_warnings benchmark::benchmark)
endif()

# preview_bench: POST /api/preview's time to the first frame (issue 14).
if(SODA_BUILD_SERVER)
  add_executable(preview_bench preview_bench.cpp)
  target_link_libraries(preview_bench PRIVATE sodasumo_server_lib soda_warnings benchmark::benchmark)
  target_compile_definitions(preview_bench PRIVATE
    SODA_SHARED_MODELS="${SODA_SHARED_MODELS}"
    SODA_PROJECT_MODELS="${CMAKE_SOURCE_DIR}/models")
endif()

# claim_bench: the work queue's claim and complete on PostgreSQL, with SQLite
# as the baseline (issue 16, docs/scale.md). A plain program (sessions are
# threads with their own connections); needs a running PostgreSQL.
if(SODA_BUILD_SERVER)
  add_executable(claim_bench claim_bench.cpp)
  target_link_libraries(claim_bench PRIVATE sodasumo_server_lib soda_warnings)
endif()
