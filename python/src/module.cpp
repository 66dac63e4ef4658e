// The Python module `sodasumo`: the engine (soda_common) with the GIL released
// while bouts run. Results are the engine's own, so a bout from Python is the
// CLI's bout bit for bit (python/tests/test_cli_agreement.py).
//
// Invariants:
// - A Model is a soda::model by value. Edits through the NumPy setters are
//   checked for what the engine relies on (link ends in range and distinct) at
//   once; Model.check() runs the loader's full checks and limits.
// - bouts() copies the models before releasing the GIL, so another Python
//   thread editing a Model cannot race a running bout; results come back in
//   the order of the pairs.
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "soda/bout.hpp"
#include "soda/bout_batch.hpp"
#include "soda/frame_sink.hpp"
#include "soda/model_hash.hpp"
#include "soda/model_xml.hpp"
#include "soda/solo.hpp"
#include "soda/variation.hpp"
#include "soda/vector_kernels.hpp"

namespace py = pybind11;

namespace {

using array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Created once at import and never freed: a py::object here would be released
// by a static destructor after the interpreter has finalized.
PyObject* load_error_type = nullptr;

[[noreturn]] void raise_load_error(const soda::load_error& e, const std::string& subject) {
  const std::string text = subject.empty() ? e.to_string() : subject + ": " + e.to_string();
  py::object err = py::reinterpret_borrow<py::object>(load_error_type)(text);
  err.attr("where") = e.where;
  err.attr("message") = e.message;
  PyErr_SetObject(load_error_type, err.ptr());
  throw py::error_already_set();
}

// A string holding '<' is XML; anything else (str or os.PathLike) is a path,
// and the model is then named after the file's stem, as the CLI names it.
soda::model load(const py::object& source) {
  std::string text, subject, stem;
  if (py::isinstance<py::str>(source) && py::cast<std::string>(source).find('<') != std::string::npos) {
    text = py::cast<std::string>(source);
  } else if (py::isinstance<py::bytes>(source)) {
    text = py::cast<std::string>(source);
  } else {
    const std::string path = py::cast<std::string>(py::module_::import("os").attr("fspath")(source));
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      PyErr_SetFromErrnoWithFilename(PyExc_OSError, path.c_str());
      throw py::error_already_set();
    }
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
    subject = path;
    stem = std::filesystem::path(path).stem().string();
  }
  auto m = soda::load_model(text);
  if (!m) raise_load_error(m.error(), subject);
  if (!stem.empty()) m->name = stem;
  return std::move(*m);
}

soda::ruleset to_ruleset(const std::string& name) {
  const auto r = soda::parse_ruleset(name);
  if (!r) throw py::value_error("unknown ruleset '" + name + "'; use classic or arena");
  return *r;
}

soda::direction to_direction(const std::string& name) {
  const auto d = soda::parse_direction(name);
  if (!d) throw py::value_error("unknown direction '" + name + "'; use as-saved, inverted, mirrored or auto");
  return *d;
}

soda::bout_settings settings_of(const std::string& ruleset, int seconds, const std::string& left,
                                const std::string& right) {
  if (seconds < 1 || seconds > soda::max_bout_seconds)
    throw py::value_error("seconds must be in [1, " + std::to_string(soda::max_bout_seconds) + "]");
  soda::bout_settings s;
  s.rules = to_ruleset(ruleset);
  s.seconds = seconds;
  s.left = to_direction(left);
  s.right = to_direction(right);
  return s;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// Columns of a rows x cols array, checked.
array rows_of(const array& a, py::ssize_t cols, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != cols)
    throw py::value_error(std::string(what) + " must be an array of shape (n, " + std::to_string(cols) + ")");
  return a;
}

int end_index(double v, std::size_t masses, const char* what) {
  const auto i = static_cast<long long>(v);
  if (static_cast<double>(i) != v || i < 0 || static_cast<std::size_t>(i) >= masses)
    throw py::value_error(std::string(what) + " end " + std::to_string(v) + " is not the index of a mass");
  return static_cast<int>(i);
}

template <class Link>
void check_links(const std::vector<Link>& links, std::size_t masses, const char* what) {
  for (const auto& l : links) {
    if (l.a < 0 || l.b < 0 || static_cast<std::size_t>(l.a) >= masses || static_cast<std::size_t>(l.b) >= masses)
      throw py::value_error(std::string(what) + " refers to a mass that no longer exists");
    if (l.a == l.b) throw py::value_error(std::string(what) + " has both ends on one mass");
  }
}

array masses_array(const soda::model& m) {
  array out({static_cast<py::ssize_t>(m.masses.size()), py::ssize_t{4}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.masses.size(); ++i) {
    const auto& p = m.masses[i];
    const auto r = static_cast<py::ssize_t>(i);
    v(r, 0) = p.x, v(r, 1) = p.y, v(r, 2) = p.vx, v(r, 3) = p.vy;
  }
  return out;
}

// Same count: positions change, ids stay. Another count: ids become 1..n and
// every link must still refer to an existing mass (edit the links first).
void set_masses(soda::model& m, const array& a) {
  rows_of(a, 4, "masses");
  auto v = a.unchecked<2>();
  const auto n = static_cast<std::size_t>(v.shape(0));
  if (n == 0) throw py::value_error("a model needs at least one mass");
  check_links(m.springs, n, "a spring");
  check_links(m.muscles, n, "a muscle");
  const bool renumber = n != m.masses.size();
  m.masses.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& p = m.masses[i];
    const auto r = static_cast<py::ssize_t>(i);
    if (renumber) p.id = static_cast<int>(i) + 1;
    p.x = v(r, 0), p.y = v(r, 1), p.vx = v(r, 2), p.vy = v(r, 3);
  }
}

array springs_array(const soda::model& m) {
  array out({static_cast<py::ssize_t>(m.springs.size()), py::ssize_t{3}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.springs.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    v(r, 0) = m.springs[i].a, v(r, 1) = m.springs[i].b, v(r, 2) = m.springs[i].rest_length;
  }
  return out;
}

void set_springs(soda::model& m, const array& a) {
  rows_of(a, 3, "springs");
  auto v = a.unchecked<2>();
  std::vector<soda::spring> s(static_cast<std::size_t>(v.shape(0)));
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    s[i] = {i < m.springs.size() ? m.springs[i].id : static_cast<int>(i) + 1,
            end_index(v(r, 0), m.masses.size(), "a spring"), end_index(v(r, 1), m.masses.size(), "a spring"),
            v(r, 2)};
  }
  check_links(s, m.masses.size(), "a spring");
  if (s.size() != m.springs.size())
    for (std::size_t i = 0; i < s.size(); ++i) s[i].id = static_cast<int>(i) + 1;
  m.springs = std::move(s);
}

array muscles_array(const soda::model& m) {
  array out({static_cast<py::ssize_t>(m.muscles.size()), py::ssize_t{5}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const auto& u = m.muscles[i];
    const auto r = static_cast<py::ssize_t>(i);
    v(r, 0) = u.a, v(r, 1) = u.b, v(r, 2) = u.rest_length, v(r, 3) = u.amplitude, v(r, 4) = u.phase;
  }
  return out;
}

void set_muscles(soda::model& m, const array& a) {
  rows_of(a, 5, "muscles");
  auto v = a.unchecked<2>();
  std::vector<soda::muscle> u(static_cast<std::size_t>(v.shape(0)));
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    u[i] = {static_cast<int>(i) + 1, end_index(v(r, 0), m.masses.size(), "a muscle"),
            end_index(v(r, 1), m.masses.size(), "a muscle"), v(r, 2), v(r, 3), v(r, 4)};
    if (u.size() == m.muscles.size()) u[i].id = m.muscles[i].id;
  }
  check_links(u, m.masses.size(), "a muscle");
  m.muscles = std::move(u);
}

// Every frame's positions, left masses then right masses.
class trajectory_sink : public soda::frame_sink {
 public:
  void begin(const soda::bout_setup& setup) override {
    frames_ = setup.frames;
    masses_ = setup.left_start.x.size() + setup.right_start.x.size();
    data_.reserve(static_cast<std::size_t>(frames_) * masses_ * 2);
  }
  void frame(const soda::frame_view& v) override {
    for (const auto& body : {v.left, v.right})
      for (std::size_t i = 0; i < body.x.size(); ++i) {
        data_.push_back(body.x[i]);
        data_.push_back(body.y[i]);
      }
  }
  array take() {
    array out({static_cast<py::ssize_t>(frames_), static_cast<py::ssize_t>(masses_), py::ssize_t{2}});
    std::copy(data_.begin(), data_.end(), out.mutable_data());
    return out;
  }

 private:
  int frames_ = 0;
  std::size_t masses_ = 0;
  std::vector<double> data_;
};

py::dict to_dict(const soda::bout_result& r) {
  py::dict d;
  d["ruleset"] = std::string(soda::to_string(r.rules));
  d["frames"] = r.frames;
  d["score"] = r.score;
  d["winner"] = std::string(soda::to_string(r.result));
  d["first_contact"] = r.contact ? py::object(py::dict(py::arg("frame") = r.contact->frame, py::arg("x") = r.contact->x))
                                 : py::object(py::none());
  d["tunnelled"] = r.tunnelled;
  d["trajectory_hash"] = hex64(r.trajectory_hash);
  return d;
}

soda::variation_outcome mutate(const soda::model& m, std::uint64_t seed, const std::optional<std::string>& op) {
  soda::rng r(seed);
  if (!op) return soda::mutate(m, r);
  const auto v = soda::parse_variation(*op);
  if (!v || *v == soda::variation::crossover) throw py::value_error("unknown mutation '" + *op + "'");
  return soda::mutate(m, *v, r);
}

}  // namespace

PYBIND11_MODULE(sodasumo, mod) {
  mod.doc() = "SodaSumo's engine: load SodaConstructor models, edit them, play bouts, vary them.";
  load_error_type = PyErr_NewExceptionWithDoc("sodasumo.LoadError",
                                              "A model the loader refuses; .where locates it (\"line 12\", "
                                              "\"Spring#7\"), .message says why, as the CLI does.",
                                              PyExc_ValueError, nullptr);
  if (!load_error_type) throw py::error_already_set();
  mod.attr("LoadError") = py::handle(load_error_type);
  // The kernels as the CLI and soda_bench choose them: with the variable set,
  // all three run the same path, so a comparison of their times stays one of
  // like with like (bench/python_bench.py checks it).
  if (const char* word = std::getenv("SODASUMO_VECTOR_KERNELS")) {
    const auto kernels = soda::parse_vector_kernels(word);
    if (!kernels)
      throw py::import_error("SODASUMO_VECTOR_KERNELS must be 'widest' or 'baseline', not '" + std::string(word) + "'");
    soda::use_vector_kernels(*kernels);
  }
  mod.def(
      "vector_kernels", [] { return std::string(soda::vector_kernels_in_use()); },
      "The instruction set of the engine's kernels here: avx512f, avx2, sse2 or scalar (same bits whichever)");
  mod.attr("FRAMES_PER_SECOND") = soda::frames_per_second;
  mod.attr("MAX_BOUT_SECONDS") = soda::max_bout_seconds;

  py::class_<soda::wave>(mod, "Wave")
      .def_readwrite("amplitude", &soda::wave::amplitude)
      .def_readwrite("phase", &soda::wave::phase, "cycles")
      .def_readwrite("speed", &soda::wave::speed, "cycles per frame")
      .def_readwrite("direction", &soda::wave::direction);

  py::class_<soda::model>(mod, "Model")
      .def_readwrite("name", &soda::model::name)
      .def_readwrite("comment", &soda::model::comment)
      .def_readwrite("friction", &soda::model::friction)
      .def_readwrite("gravity", &soda::model::gravity)
      .def_readwrite("springyness", &soda::model::springyness, "the spring constant k of the whole model")
      .def_property(
          "wave", [](soda::model& m) -> soda::wave& { return m.wave_; },
          [](soda::model& m, const soda::wave& w) { m.wave_ = w; }, py::return_value_policy::reference_internal)
      .def_property("masses", &masses_array, &set_masses, "(n, 4) array of x, y, vx, vy (a copy; assign to edit)")
      .def_property("springs", &springs_array, &set_springs, "(n, 3) array of a, b (mass indices), rest length")
      .def_property("muscles", &muscles_array, &set_muscles,
                    "(n, 5) array of a, b (mass indices), rest length, amplitude, phase (cycles)")
      .def("to_xml", &soda::export_model, "SodaConstructor v2 XML that load() reads back exactly")
      .def_property_readonly("canonical_hash", &soda::canonical_hash)
      .def(
          "check",
          [](soda::model& m) {
            soda::model copy = m;
            auto loaded = soda::load_model(soda::export_model(copy));
            if (!loaded) raise_load_error(loaded.error(), m.name);
          },
          "Raise LoadError if the loader would refuse this model (checks and limits)")
      .def("copy", [](const soda::model& m) { return m; })
      .def("__copy__", [](const soda::model& m) { return m; })
      .def("__deepcopy__", [](const soda::model& m, py::dict) { return m; })
      .def(py::self == py::self)
      .def("__repr__", [](const soda::model& m) {
        return "<sodasumo.Model '" + m.name + "': " + std::to_string(m.masses.size()) + " masses, " +
               std::to_string(m.springs.size()) + " springs, " + std::to_string(m.muscles.size()) + " muscles>";
      });

  py::class_<soda::bout_result>(mod, "BoutResult")
      .def_readonly("score", &soda::bout_result::score, "> 0: the left wins by that much; < 0: the right")
      .def_property_readonly("winner", [](const soda::bout_result& r) { return std::string(soda::to_string(r.result)); })
      .def_property_readonly("contact",
                             [](const soda::bout_result& r) -> py::object {
                               if (!r.contact) return py::none();
                               return py::make_tuple(r.contact->frame, r.contact->x);
                             },
                             "(frame, x) of the first hit, or None")
      .def_readonly("trajectory_hash", &soda::bout_result::trajectory_hash, "XXH3-64 of every frame's positions")
      .def_property_readonly("trajectory_hash_hex", [](const soda::bout_result& r) { return hex64(r.trajectory_hash); })
      .def_readonly("tunnelled", &soda::bout_result::tunnelled)
      .def_readonly("frames", &soda::bout_result::frames)
      .def_property_readonly("left_flipped", [](const soda::bout_result& r) { return r.left.flipped; })
      .def_property_readonly("right_flipped", [](const soda::bout_result& r) { return r.right.flipped; })
      .def("to_dict", &to_dict, "The fields `sodasumo bout --json` prints for the result")
      .def("__repr__", [](const soda::bout_result& r) { return "<sodasumo.BoutResult " + soda::describe(r) + ">"; });

  py::class_<soda::variation_outcome>(mod, "Variation")
      .def_readonly("child", &soda::variation_outcome::child)
      .def_property_readonly("op", [](const soda::variation_outcome& v) { return std::string(soda::to_string(v.op)); })
      .def_readonly("attempts", &soda::variation_outcome::attempts)
      .def_readonly("failure", &soda::variation_outcome::failure, "empty, or why no valid child was found")
      .def_property_readonly("ok", &soda::variation_outcome::ok);

  mod.def("load", &load, py::arg("xml_or_path"),
          "A model from XML text (a str holding '<', or bytes) or a path; raises LoadError as the CLI reports it");

  mod.def(
      "bout",
      [](const soda::model& a, const soda::model& b, const std::string& ruleset, int seconds, const std::string& left,
         const std::string& right) {
        const soda::bout_settings s = settings_of(ruleset, seconds, left, right);
        py::gil_scoped_release unlocked;
        return soda::run_bout(a, b, s);
      },
      py::arg("a"), py::arg("b"), py::kw_only(), py::arg("ruleset") = "classic", py::arg("seconds") = 60,
      py::arg("left") = "auto", py::arg("right") = "auto", "One bout, a on the left; the CLI's defaults");

  mod.def(
      "bouts",
      [](const std::vector<std::pair<const soda::model*, const soda::model*>>& pairs, int threads,
         const std::string& ruleset, int seconds, const std::string& left, const std::string& right) {
        const soda::bout_settings s = settings_of(ruleset, seconds, left, right);
        std::map<const soda::model*, std::size_t> index;
        std::vector<soda::model> models;
        for (const auto& [a, b] : pairs)
          for (const soda::model* m : {a, b})
            if (index.emplace(m, models.size()).second) models.push_back(*m);
        std::vector<soda::bout_job> jobs;
        jobs.reserve(pairs.size());
        for (const auto& [a, b] : pairs) jobs.push_back({&models[index[a]], &models[index[b]], s});
        py::gil_scoped_release unlocked;
        return soda::run_bouts(jobs, threads);
      },
      py::arg("pairs"), py::kw_only(), py::arg("threads") = 0, py::arg("ruleset") = "classic",
      py::arg("seconds") = 60, py::arg("left") = "auto", py::arg("right") = "auto",
      "Bouts of (left, right) pairs on `threads` threads (0: all cores), the GIL released; results in pair order");

  mod.def(
      "trajectory",
      [](const soda::model& a, const soda::model& b, const std::string& ruleset, int seconds, const std::string& left,
         const std::string& right) {
        const soda::bout_settings s = settings_of(ruleset, seconds, left, right);
        trajectory_sink sink;
        {
          py::gil_scoped_release unlocked;
          soda::run_bout(a, b, s, &sink);
        }
        return sink.take();
      },
      py::arg("a"), py::arg("b"), py::kw_only(), py::arg("ruleset") = "classic", py::arg("seconds") = 60,
      py::arg("left") = "auto", py::arg("right") = "auto",
      "Positions after every frame: an array of frames x (a's masses then b's) x 2 (x, y)");

  mod.def(
      "solo",
      [](const soda::model& m, int seconds) {
        if (seconds < 1 || seconds > soda::max_bout_seconds) throw py::value_error("seconds out of range");
        py::gil_scoped_release unlocked;
        return soda::solo_distance(m, seconds);
      },
      py::arg("model"), py::arg("seconds") = 60, "Pixels the centroid walks alone on classic ground (+ is right)");

  mod.def(
      "natural_direction", [](const soda::model& m) { return soda::natural_direction(m); }, py::arg("model"),
      "+1 if the model walks right alone, -1 if left (what direction='auto' uses)");

  mod.def("mutate", &mutate, py::arg("model"), py::arg("seed"), py::arg("op") = py::none(),
          "One seeded mutation (op: muscle_amplitude, muscle_phase, rest_length, world_wave, add_mass, "
          "remove_mass, add_spring, remove_spring, add_muscle, remove_muscle; None draws one)");
  mod.def(
      "crossover",
      [](const soda::model& a, const soda::model& b, std::uint64_t seed) {
        soda::rng r(seed);
        return soda::crossover(a, b, r);
      },
      py::arg("a"), py::arg("b"), py::arg("seed"), "a's masses left of a cut joined to b's right of one, seeded");
}
