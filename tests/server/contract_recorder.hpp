// Records every exchange the server tests have with the real server, so that
// web/test/contract/ can check each one against docs/openapi.yaml and
// docs/live.schema.json. Off unless SODASUMO_CONTRACT_DIR names a folder;
// then each test process appends one JSON object a line to its own file
// there (ctest runs tests in parallel processes). Thread-safe: tests that
// fire requests from many threads share one file under a mutex.
#pragma once

#include <string>

#include "test_http.hpp"

namespace soda::test::contract {

// An HTTP request and its answer. `request_type` is the Content-Type sent.
void record_http(const std::string& method, const std::string& target,
                 const std::string& request_type, const std::string& request_body,
                 const http_result& response);
// A WebSocket text message the server sent on `target`.
void record_ws_text(const std::string& target, const std::string& text);

}  // namespace soda::test::contract
