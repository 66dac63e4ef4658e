// docs/openapi.yaml describes exactly the routes the server has: every
// (method, path) in the route table is documented, and nothing else is; and
// the server publishes that document at GET /api/openapi.yaml. Whether the
// document is valid OpenAPI, and whether every answer the tests see matches
// it, is web/test/openapi.test.mjs's and web/test/contract/'s to check.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "http/api.hpp"
#include "server_fixture.hpp"

namespace {

// Reads the `paths:` block: a path key at two spaces, its methods at four.
std::set<std::string> documented_routes(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << "cannot read " << file;
  std::set<std::string> out;
  std::string line, path;
  bool in_paths = false;
  while (std::getline(in, line)) {
    if (line == "paths:") {
      in_paths = true;
      continue;
    }
    if (!in_paths) continue;
    if (!line.empty() && line[0] != ' ' && line[0] != '#') break;  // the next top-level key
    if (line.rfind("  /", 0) == 0 && line.back() == ':') {
      path = line.substr(2, line.size() - 3);
    } else if (line.size() > 5 && line.rfind("    ", 0) == 0 && line[4] != ' ' && line.back() == ':') {
      const auto method = line.substr(4, line.size() - 5);
      static const std::set<std::string> methods = {"get", "post", "put", "delete", "patch"};
      if (methods.contains(method)) {
        std::string upper;
        for (char c : method) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        out.insert(upper + " " + path);
      }
    }
  }
  return out;
}

TEST(OpenApi, DescribesExactlyTheServersRoutes) {
  const auto documented = documented_routes(SODA_SOURCE_DIR "/docs/openapi.yaml");
  const auto names = soda::server::http::api::route_names();
  const std::set<std::string> served(names.begin(), names.end());
  for (const auto& r : served) EXPECT_TRUE(documented.contains(r)) << r << " is not in docs/openapi.yaml";
  for (const auto& r : documented) EXPECT_TRUE(served.contains(r)) << r << " is documented but not served";
}

TEST(OpenApi, TheServerPublishesTheDocumentItWasBuiltWith) {
  soda::test::temp_dir dir;
  auto c = soda::test::test_config(dir.path() / "openapi.db");
  c.ladder = false;
  soda::test::running_server server(std::move(c));
  const auto r = soda::test::http_get(server.port(), "/api/openapi.yaml");
  EXPECT_EQ(r.status, 200u);
  EXPECT_EQ(r.header("content-type"), "application/yaml");
  EXPECT_EQ(r.body, soda::test::read_text(SODA_SOURCE_DIR "/docs/openapi.yaml"));
  EXPECT_TRUE(r.body.starts_with("openapi: 3.0.3\n"));

  soda::test::connection other(server.port());
  EXPECT_EQ(other.request("POST", "/api/openapi.yaml", "{}").status, 405u);
}

}  // namespace
