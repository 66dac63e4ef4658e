// Timings of the classic engine: parsing a model from bytes, solo steps per
// second, and whole 60 s bouts (3001 frames, directions as saved on both sides,
// i.e. no flips, which is how the 2008 engine's timings were taken) with the
// broad phase on and off.
//
// Models are read and parsed once, before anything is timed; the timed loop is
// exactly what a caller pays for one bout after loading. The broad phase is
// exact, so before a pair is timed both variants are run once and must give
// the same trajectory hash: a fast wrong answer is not a result.
//
// Real models come from SODA_SHARED_MODELS (environment, else the compile-time
// default); the project's own models from SODA_PROJECT_MODELS likewise. Both
// are enumerated at run time; whatever is absent is skipped with a note.
// SODASUMO_VECTOR_KERNELS=baseline times the SSE2 path that CPUs without
// AVX-512F take (docs/cli.md); the kernels used are in the report's context.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "soda/bout.hpp"
#include "soda/classic/simulation.hpp"
#include "soda/model_xml.hpp"
#include "soda/vector_kernels.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int bout_seconds = 60;
constexpr double arena_width = 850;

fs::path dir_from_env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return fs::path(v && *v ? v : fallback);
}

struct loaded {
  std::optional<soda::model> model;
  std::string error;  // why model is empty
};

// Benchmarks hold pointers into this map for the whole run; std::map never
// moves its elements.
std::map<fs::path, loaded>& cache() {
  static std::map<fs::path, loaded> models;
  return models;
}

const loaded& load(const fs::path& p) {
  auto [it, inserted] = cache().try_emplace(p);
  if (!inserted) return it->second;
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    it->second.error = "cannot read " + p.string();
    return it->second;
  }
  std::ostringstream text;
  text << in.rdbuf();
  auto m = soda::load_model(text.str());
  if (!m) {
    it->second.error = p.string() + ": " + m.error().to_string();
    return it->second;
  }
  if (m->name.empty()) m->name = p.stem().string();
  it->second.model = std::move(*m);
  return it->second;
}

std::vector<fs::path> xml_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".xml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

soda::bout_settings no_flips(bool broad) {
  soda::bout_settings s;
  s.seconds = bout_seconds;
  s.left = soda::direction::as_saved;
  s.right = soda::direction::as_saved;
  s.arena_width = arena_width;
  s.use_broad_phase = broad;
  return s;
}

// One solo run is a whole bout's worth of frames, so every iteration starts from
// the file's state instead of drifting into whatever a creature does after
// minutes alone; construction is microseconds against milliseconds of steps.
void bm_solo(benchmark::State& state, const loaded* m) {
  if (!m->model) {
    state.SkipWithError(m->error.c_str());
    return;
  }
  const int frames = soda::frames_for(bout_seconds);
  for (auto _ : state) {
    soda::classic::simulation sim(*m->model, nullptr, arena_width, false, false, true);
    while (sim.frame() < frames) sim.step();
    benchmark::DoNotOptimize(sim.left().x.data());
    benchmark::ClobberMemory();
  }
  state.counters["steps/s"] =
      benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
}

// Parsing alone, from bytes already in memory: the part of a process's time
// that is neither start-up nor physics.
void bm_load(benchmark::State& state, const fs::path* p) {
  std::ifstream in(*p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  for (auto _ : state) {
    auto m = soda::load_model(xml);
    if (!m) {
      state.SkipWithError(m.error().to_string().c_str());
      break;
    }
    benchmark::DoNotOptimize(m->masses.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(xml.size()));
}

// Whether the broad phase and all pairs agree on this pair, computed once per
// pair however many repetitions are asked for.
bool variants_agree(const soda::model& l, const soda::model& r) {
  static std::map<std::pair<const soda::model*, const soda::model*>, bool> known;
  auto [it, inserted] = known.try_emplace({&l, &r}, false);
  if (inserted)
    it->second = soda::run_bout(l, r, no_flips(true)).trajectory_hash ==
                 soda::run_bout(l, r, no_flips(false)).trajectory_hash;
  return it->second;
}

void bm_bout(benchmark::State& state, const loaded* l, const loaded* r, bool broad) {
  for (const loaded* m : {l, r})
    if (!m->model) {
      state.SkipWithError(m->error.c_str());
      return;
    }
  if (!variants_agree(*l->model, *r->model)) {
    state.SkipWithError("broad phase and all pairs give different trajectories");
    return;
  }
  const soda::bout_settings settings = no_flips(broad);
  for (auto _ : state) {
    const soda::bout_result result = soda::run_bout(*l->model, *r->model, settings);
    benchmark::DoNotOptimize(result.trajectory_hash);
  }
  state.counters["frames/s"] = benchmark::Counter(soda::frames_for(bout_seconds),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

// The arena rules on the same pair and settings, for the arena/classic cost
// ratio (docs/arena-rules.md): compare with the broad_phase line of the pair.
void bm_arena_bout(benchmark::State& state, const loaded* l, const loaded* r) {
  for (const loaded* m : {l, r})
    if (!m->model) {
      state.SkipWithError(m->error.c_str());
      return;
    }
  soda::bout_settings settings = no_flips(true);
  settings.rules = soda::ruleset::arena;
  for (auto _ : state) {
    const soda::bout_result result = soda::run_bout(*l->model, *r->model, settings);
    benchmark::DoNotOptimize(result.trajectory_hash);
  }
  state.counters["frames/s"] = benchmark::Counter(soda::frames_for(bout_seconds),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

void register_bout(const std::string& group, const fs::path& a, const fs::path& b) {
  const loaded* l = &load(a);
  const loaded* r = &load(b);
  const std::string pair = a.stem().string() + "-" + b.stem().string();
  for (const bool broad : {true, false})
    benchmark::RegisterBenchmark((group + "/" + pair + (broad ? "/broad_phase" : "/all_pairs")).c_str(),
                                 bm_bout, l, r, broad)
        ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark((group + "/" + pair + "/arena").c_str(), bm_arena_bout, l, r)
      ->Unit(benchmark::kMillisecond);
}

void register_shared(const fs::path& dir) {
  if (!fs::is_regular_file(dir / "daintywalker.xml")) {
    std::fprintf(stderr, "note: no real models at %s (set SODA_SHARED_MODELS); skipping them\n",
                 dir.string().c_str());
    return;
  }
  static std::vector<fs::path> files;  // bm_load keeps pointers into it
  const char* names[] = {"daintywalker", "carefulslug", "monster_truck", "climber", "treader", "car"};
  for (const char* name : names) files.push_back(dir / (std::string(name) + ".xml"));
  for (const fs::path& f : files)
    benchmark::RegisterBenchmark(("load/" + f.stem().string()).c_str(), bm_load, &f)
        ->Unit(benchmark::kMicrosecond);
  for (const fs::path& f : files)
    benchmark::RegisterBenchmark(("solo/" + f.stem().string()).c_str(), bm_solo, &load(f))
        ->Unit(benchmark::kMicrosecond);
  // The three pairs the 2008 engine was timed on (docs/benchmarks.md).
  const std::pair<const char*, const char*> pairs[] = {
      {"daintywalker", "carefulslug"}, {"climber", "monster_truck"}, {"car", "treader"}};
  for (const auto& [a, b] : pairs)
    register_bout("bout", dir / (std::string(a) + ".xml"), dir / (std::string(b) + ".xml"));
}

// The project's own models are being written alongside this code, so the set
// is whatever the folder holds today: neighbours in name order, a few pairs.
void register_project(const fs::path& dir) {
  const std::vector<fs::path> files = xml_files(dir);
  if (files.empty()) {
    std::fprintf(stderr, "note: no project models in %s; skipping them\n", dir.string().c_str());
    return;
  }
  constexpr std::size_t max_pairs = 4;
  if (files.size() == 1) {
    register_bout("project_bout", files[0], files[0]);
    return;
  }
  for (std::size_t i = 0; i + 1 < files.size() && i < max_pairs; ++i)
    register_bout("project_bout", files[i], files[i + 1]);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (const char* word = std::getenv("SODASUMO_VECTOR_KERNELS")) {
    const auto kernels = soda::parse_vector_kernels(word);
    if (!kernels) {
      std::fprintf(stderr, "soda_bench: SODASUMO_VECTOR_KERNELS must be 'widest' or 'baseline', not '%s'.\n", word);
      return 2;
    }
    soda::use_vector_kernels(*kernels);
  }
  benchmark::AddCustomContext("vector_kernels", std::string(soda::vector_kernels_in_use()));
  const fs::path shared = dir_from_env("SODA_SHARED_MODELS", SODA_SHARED_MODELS);
  const fs::path project = dir_from_env("SODA_PROJECT_MODELS", SODA_PROJECT_MODELS);
  benchmark::AddCustomContext("shared_models", shared.string());
  benchmark::AddCustomContext("project_models", project.string());
  register_shared(shared);
  register_project(project);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
