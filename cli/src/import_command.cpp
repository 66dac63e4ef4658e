// `sodasumo import URL|user/model [--name N]`: asks the server to fetch a
// model file (POST /api/models/import). The CLI never fetches the file
// itself: the server's allowlist and limits decide, and a refusal comes back
// as the server's one sentence.
#include <memory>
#include <ostream>

#include "cli.hpp"
#include "client_commands.hpp"

namespace soda::cli {

namespace {

using nlohmann::json;

struct import_options {
  remote_options remote;
  std::string source;
  std::string name;
};

bool is_ref(const std::string& s) {
  const auto slash = s.find('/');
  return slash != std::string::npos && slash > 0 && slash + 1 < s.size() &&
         s.find('/', slash + 1) == std::string::npos && s.find(':') == std::string::npos;
}

int run_import(const import_options& o, context& ctx) {
  json body;
  if (o.source.find("://") != std::string::npos) {
    body["url"] = o.source;
  } else if (is_ref(o.source)) {
    body["ref"] = o.source;
  } else {
    throw cli_error(usage, "'" + o.source + "' is neither a URL (https://host/file.xml) nor user/model.");
  }
  if (!o.name.empty()) body["name"] = o.name;
  const auto server = resolve_server(o.remote);
  const auto token = resolve_token(o.remote, server);
  http::client client(server);
  const auto r = client.post("/api/models/import", body.dump(), "application/json",
                             {{"Authorization", "Bearer " + token}});
  if (r.status < 200 || r.status > 299) throw api_error(r, server);  // the server's sentence names the URL
  const auto m = json::parse(r.body, nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    throw cli_error(server_error, "the server at " + server.base + " sent an answer that is not JSON.");
  }
  if (o.remote.json) {
    *ctx.out << m.dump(2) << "\n";
  } else {
    *ctx.out << o.source << ": model " << text_of(m, "id") << " (" << text_of(m, "name") << ", "
             << text_of(m, "masses") << " masses, " << text_of(m, "springs") << " springs, "
             << text_of(m, "muscles") << " muscles)\n";
  }
  return ok;
}

}  // namespace

void add_import_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<import_options>();
  CLI::App* cmd = app.add_subcommand("import", "Have the server fetch a model file by URL or user/model and add it");
  cmd->add_option("source", o->source, "An http(s) URL, or user/model for the server's URL template")->required();
  cmd->add_option("--name", o->name, "Name on the ladder (else the model's own, else the file's name)");
  add_server_option(cmd, o->remote, ctx);
  add_token_option(cmd, o->remote);
  cmd->callback([o, &ctx] {
    ctx.action = [o, &ctx] {
      try {
        return run_import(*o, ctx);
      } catch (const json::exception&) {
        throw cli_error(server_error, "the server sent an answer this sodasumo does not understand.");
      }
    };
  });
}

}  // namespace soda::cli
