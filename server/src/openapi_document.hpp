// docs/openapi.yaml as it was when the server was built (generated from
// server/src/openapi_document.cpp.in by cmake/embed_openapi.cmake).
#pragma once

#include <string_view>

namespace soda::server {

std::string_view openapi_document();

}  // namespace soda::server
