#include "evolve/breeder.hpp"

#include <cstdlib>
#include <sstream>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "files.hpp"
#include "soda/model_xml.hpp"

namespace soda::evolve {

using nlohmann::json;
using cli::cli_error;

std::string breeder_input(const generation_report& report, std::uint64_t seed, const ga_settings& s) {
  std::string out;
  out += json{{"type", "generation"},
              {"generation", report.generation},
              {"population", report.population.size()},
              {"seed", seed},
              {"ruleset", std::string(to_string(s.bout.rules))},
              {"seconds", s.bout.seconds},
              {"best", report.best},
              {"median", report.median},
              {"hall_of_fame", report.hall_of_fame}}
             .dump() +
         "\n";
  for (std::size_t i = 0; i < report.population.size(); ++i) {
    const individual& ind = report.population[i];
    out += json{{"type", "individual"},
                {"index", i},
                {"fitness", ind.fitness},
                {"opponent_points", ind.opponent_points},
                {"hash", ind.hash},
                {"origin", ind.origin},
                {"xml", export_model(ind.creature)}}
               .dump() +
           "\n";
  }
  out += json{{"type", "end"}}.dump() + "\n";
  return out;
}

std::vector<model> parse_breeder_output(const std::string& text, std::size_t expected, int generation) {
  std::vector<model> children;
  std::istringstream in(text);
  std::string line;
  const std::string who = "the breeder (generation " + std::to_string(generation) + ")";
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("xml") || !j["xml"].is_string())
      throw cli_error(cli::bad_input, who + " wrote line " + std::to_string(n) +
                                          ", which is not a JSON object with an \"xml\" string.");
    auto m = load_model(j["xml"].get<std::string>());
    if (!m)
      throw cli_error(cli::bad_input,
                      who + " wrote child " + std::to_string(children.size() + 1) + ", which the loader refuses: " +
                          m.error().to_string() + ".");
    m->name = "g" + std::to_string(generation + 1) + "-" + std::to_string(children.size() + 1);
    children.push_back(std::move(*m));
  }
  if (children.size() != expected)
    throw cli_error(cli::bad_input, who + " wrote " + std::to_string(children.size()) + " children, not " +
                                        std::to_string(expected) + ".");
  return children;
}

std::vector<model> run_breeder(const std::string& command, const std::filesystem::path& work_dir,
                               const generation_report& report, std::uint64_t seed, const ga_settings& s) {
  const auto in = work_dir / "breeder_in.jsonl";
  const auto out = work_dir / "breeder_out.jsonl";
  const std::string input = breeder_input(report, seed, s);
  cli::write_bytes(in.string(), input.data(), input.size());
  auto quote = [](const std::string& p) {
    std::string q = "'";
    for (const char c : p) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string line = "(" + command + ") < " + quote(in.string()) + " > " + quote(out.string());
  const int status = std::system(line.c_str());
  if (status == -1) throw cli_error(cli::io_error, "could not start the breeder '" + command + "'.");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw cli_error(cli::bad_input, "the breeder '" + command + "' failed in generation " +
                                        std::to_string(report.generation) + " (exit status " +
                                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ").");
  return parse_breeder_output(cli::read_text(out.string()), report.population.size(), report.generation);
}

}  // namespace soda::evolve
