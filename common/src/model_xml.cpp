// SodaConstructor v2 XML <-> soda::model.
//
// The file is an object graph: ConstructorApplication > field "model" > Model,
// whose fields hold the physics parameters, the "nodes" list (Mass#n and
// Node#n objects), the "springs" list (Spring#n and Muscle#n objects whose ends
// are <ref refid="Mass#n"/>) and the "wave". The loader reads that structure,
// not the 2008 SAX state machine, so it does not share that parser's
// order-dependence; on every well-formed file the two read the same values.
// Every refusal names the element (id or line) and what is wrong. Text is
// UTF-8: a file that is not is refused before parsing, and a string the parser
// made from a character reference (&#xD800;) is checked where it is read, so
// every name, id and message the loader hands out is well-formed.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <pugixml.hpp>

#include "soda/model_xml.hpp"
#include "soda/utf8.hpp"

namespace soda {

namespace {

constexpr const char* application_type = "com.sodaplay.soda.constructor2.ConstructorApplication";
constexpr const char* model_type = "com.sodaplay.soda.constructor2.model.Model";
constexpr const char* type_prefix = "com.sodaplay.soda.constructor2.model.";

struct failure {
  load_error error;
};

class reader {
 public:
  reader(std::string_view text, const model_limits& limits) : text_(text), limits_(limits) {}

  // Where an error is, spelled out (at()) only if there is one: a well-formed
  // model needs no line numbers.
  struct place {
    const std::string& id;
    pugi::xml_node node;
  };

  std::string line_of(const pugi::xml_node& n) const {
    const std::ptrdiff_t offset = n.offset_debug();
    if (offset < 0) return {};
    if (!lines_indexed_) {
      for (std::size_t i = 0; i < text_.size(); ++i)
        if (text_[i] == '\n') line_starts_.push_back(i + 1);
      lines_indexed_ = true;
    }
    const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(),
                                        static_cast<std::size_t>(offset));
    return "line " + std::to_string(1 + (after - line_starts_.begin()));
  }

  // The repair is a last guard: the ids and values quoted in messages are
  // checked where they are read, so it should never change anything.
  [[noreturn]] void fail(std::string where, std::string message) const {
    throw failure{{repair_utf8(where), repair_utf8(message)}};
  }
  [[noreturn]] void fail(const place& p, std::string message) const { fail(at(p.id, p.node), std::move(message)); }
  [[noreturn]] void fail_at(const pugi::xml_node& n, std::string message) const {
    fail(line_of(n), std::move(message));
  }

  // "Mass#12" -> 12, for the given kind.
  std::optional<int> id_number(std::string_view id, std::string_view kind) const {
    if (id.size() <= kind.size() + 1 || id.substr(0, kind.size()) != kind || id[kind.size()] != '#')
      return std::nullopt;
    int n = 0;
    const char* first = id.data() + kind.size() + 1;
    const char* last = id.data() + id.size();
    auto [ptr, ec] = std::from_chars(first, last, n);
    if (ec != std::errc() || ptr != last || n < 1) return std::nullopt;
    return n;
  }

  // Text the parser produced (an attribute or element value), refused unless
  // well-formed: character references can spell surrogates and code points
  // beyond U+10FFFF, which are not UTF-8.
  std::string checked_text(const char* text, const pugi::xml_node& n, const char* what) const {
    const std::string_view s = text;
    if (!valid_utf8(s)) {
      fail_at(n, std::string(what) + " is not valid UTF-8 (" + describe_invalid_utf8(s) +
                     "; a character reference to a surrogate or beyond U+10FFFF?): '" +
                     escape_utf8(truncate_utf8(s, 40)) + "'");
    }
    return std::string(s);
  }

  static pugi::xml_node field(const pugi::xml_node& object, const char* name) {
    return object.find_child_by_attribute("field", "name", name);
  }

  // "Mass#3 (line 17)": the object's id and the line of the node at fault.
  std::string at(const std::string& id, const pugi::xml_node& n) const {
    const std::string line = line_of(n);
    if (id.empty()) return line;
    return line.empty() ? id : id + " (" + line + ")";
  }

  // The number in field `name` of `object`, checked to lie in [lo, hi].
  double number(const pugi::xml_node& f, const std::string& id, const char* name, double lo,
                double hi) const {
    const place where{id, f};
    const pugi::xml_node value = f.first_child();
    if (std::strcmp(value.name(), "double") != 0 && std::strcmp(value.name(), "int") != 0 &&
        std::strcmp(value.name(), "float") != 0)
      fail(where, std::string(name) + " must be a <double>");
    std::string_view s = value.text().get();
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    double v = 0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size())
      fail(where, std::string(name) + " is not a number: '" + escape_utf8(truncate_utf8(s, 40)) + "'");
    if (!std::isfinite(v)) fail(where, std::string(name) + " is not finite");
    if (v < lo || v > hi)
      fail(where, std::string(name) + " = " + std::to_string(v) + " is outside the allowed range [" +
                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  double required(const pugi::xml_node& object, const char* name, const std::string& id, double lo,
                  double hi) const {
    const pugi::xml_node f = field(object, name);
    if (!f) fail(at(id, object), std::string("missing field '") + name + "'");
    return number(f, id, name, lo, hi);
  }

  double optional_number(const pugi::xml_node& object, const char* name, const std::string& id,
                         double fallback, double lo, double hi) const {
    const pugi::xml_node f = field(object, name);
    return f ? number(f, id, name, lo, hi) : fallback;
  }

  model read(const pugi::xml_document& doc) {
    const pugi::xml_node app = doc.find_child_by_attribute("object", "type", application_type);
    const pugi::xml_node mobj = app ? field(app, "model").child("object") : pugi::xml_node{};
    if (!app || !mobj || std::strcmp(mobj.attribute("type").value(), model_type) != 0) {
      const pugi::xml_node root = doc.document_element();
      fail(line_of(root), std::string("not a SodaConstructor model: expected <object type=\"") +
                              application_type + "\"> holding a " + model_type + ", found <" +
                              root.name() + ">");
    }
    model m;
    const std::string where = "Model";
    const model_limits& l = limits_;
    m.friction = required(mobj, "friction", where, 0, 1);
    m.gravity = required(mobj, "gravity", where, -l.max_abs_gravity, l.max_abs_gravity);
    m.springyness = required(mobj, "springyness", where, 0, l.max_springyness);
    m.surface_friction = optional_number(mobj, "surfaceFriction", where, 0.1, -1e9, 1e9);
    m.surface_reflection = optional_number(mobj, "surfaceReflection", where, -0.75, -1e9, 1e9);
    m.width = field(mobj, "width").child("int").text().as_int(0);
    m.height = field(mobj, "height").child("int").text().as_int(0);
    m.gravity_direction = field(mobj, "gravityDirection").child("int").text().as_int(1);
    if (auto f = field(mobj, "autoReverse")) m.auto_reverse = f.child("boolean").text().as_bool(true);
    if (auto f = field(mobj, "name")) m.name = checked_text(f.child("string").text().get(), f, "the name");
    if (auto f = field(mobj, "comment")) {
      m.comment = checked_text(f.child("string").text().get(), f, "the comment");
    }

    const pugi::xml_node wave = field(mobj, "wave").child("object");
    if (!wave) fail(at(where, mobj), "missing field 'wave'");
    const std::string wid = checked_text(wave.attribute("id").value(), wave, "the wave's id");
    m.wave_.amplitude = required(wave, "amplitude", wid, -l.max_abs_amplitude, l.max_abs_amplitude);
    m.wave_.phase = required(wave, "phase", wid, -l.max_abs_phase, l.max_abs_phase);
    m.wave_.speed = required(wave, "speed", wid, -l.max_abs_wave_speed, l.max_abs_wave_speed);
    if (auto f = field(wave, "direction")) {
      m.wave_.direction = checked_text(f.child("string").text().get(), f, "the wave's direction");
    }

    read_nodes(field(mobj, "nodes"), m);
    read_links(field(mobj, "springs"), m);
    return m;
  }

  void read_nodes(const pugi::xml_node& nodes_field, model& m) {
    if (!nodes_field) fail("Model", "missing field 'nodes' (the masses)");
    std::set<int> node_ids;
    for (const pugi::xml_node& o : nodes_field.child("list").children("object")) {
      const std::string id = checked_text(o.attribute("id").value(), o, "the object's id");
      const place where{id, o};
      const double c = limits_.max_abs_coordinate, v = limits_.max_abs_velocity;
      if (auto n = id_number(id, "Mass")) {
        if (mass_index_.count(*n)) fail(where, "duplicate id " + id);
        mass p;
        p.id = *n;
        p.x = required(o, "x", id, -c, c);
        p.y = required(o, "y", id, -c, c);
        p.vx = optional_number(o, "vx", id, 0, -v, v);
        p.vy = optional_number(o, "vy", id, 0, -v, v);
        mass_index_[*n] = 0;
        m.masses.push_back(p);
        if (m.masses.size() > limits_.max_masses)
          fail(where, "more than " + std::to_string(limits_.max_masses) + " masses");
      } else if (auto k = id_number(id, "Node")) {
        if (!node_ids.insert(*k).second) fail(where, "duplicate id " + id);
        fixed_node p;
        p.id = *k;
        p.x = required(o, "x", id, -c, c);
        p.y = required(o, "y", id, -c, c);
        m.nodes.push_back(p);
        if (m.nodes.size() > limits_.max_nodes)
          fail(where, "more than " + std::to_string(limits_.max_nodes) + " nodes");
      } else {
        fail(where, "unexpected object '" + id + "' in the nodes list (expected Mass#n or Node#n)");
      }
    }
    if (m.masses.empty()) fail("Model", "the model has no masses");
    std::sort(m.masses.begin(), m.masses.end(), [](const mass& a, const mass& b) { return a.id < b.id; });
    std::sort(m.nodes.begin(), m.nodes.end(), [](const fixed_node& a, const fixed_node& b) { return a.id < b.id; });
    for (std::size_t i = 0; i < m.masses.size(); ++i) mass_index_[m.masses[i].id] = static_cast<int>(i);
    node_ids_ = std::move(node_ids);
  }

  int end_ref(const pugi::xml_node& o, const char* which, const std::string& id) const {
    const pugi::xml_node f = field(o, which);
    if (!f) fail(at(id, o), std::string("missing end '") + which + "'");
    const place where{id, f};
    const pugi::xml_node ref = f.child("ref");
    const std::string target = checked_text(ref.attribute("refid").value(), ref, "the refid");
    if (!ref || target.empty()) fail(where, std::string("end '") + which + "' is not a <ref refid=\"Mass#n\"/>");
    if (id_number(target, "Node"))
      fail(where, std::string("end '") + which + "' refers to " + target +
                      ", a fixed point; SodaSumo does not permit fixed points in springs");
    const auto n = id_number(target, "Mass");
    if (!n) fail(where, std::string("end '") + which + "' refers to '" + target + "', which is not a mass");
    const auto it = mass_index_.find(*n);
    if (it == mass_index_.end())
      fail(where, std::string("end '") + which + "' refers to " + target + ", which does not exist");
    return it->second;
  }

  void read_links(const pugi::xml_node& springs_field, model& m) {
    if (!springs_field) return;
    std::set<int> spring_ids, muscle_ids;
    for (const pugi::xml_node& o : springs_field.child("list").children("object")) {
      const std::string id = checked_text(o.attribute("id").value(), o, "the object's id");
      const place where{id, o};
      const auto s = id_number(id, "Spring");
      const std::optional<int> u = s ? std::nullopt : id_number(id, "Muscle");
      if (!s && !u) fail(where, "unexpected object '" + id + "' in the springs list (expected Spring#n or Muscle#n)");
      if (!(s ? spring_ids : muscle_ids).insert(s ? *s : *u).second) fail(where, "duplicate id " + id);
      const int a = end_ref(o, "a", id), b = end_ref(o, "b", id);
      if (a == b) fail(where, "both ends are the same mass, Mass#" + std::to_string(m.masses[a].id));
      const double rest = required(o, "restLength", id, 0, limits_.max_rest_length);
      if (s) {
        m.springs.push_back({*s, a, b, rest});
      } else {
        const double amp = limits_.max_abs_amplitude, phase = limits_.max_abs_phase;
        m.muscles.push_back({*u, a, b, rest, required(o, "amplitude", id, -amp, amp),
                             required(o, "phase", id, -phase, phase)});
      }
      if (m.springs.size() + m.muscles.size() > limits_.max_links)
        fail(where, "more than " + std::to_string(limits_.max_links) + " springs and muscles");
    }
    std::sort(m.springs.begin(), m.springs.end(), [](const spring& a, const spring& b) { return a.id < b.id; });
    std::sort(m.muscles.begin(), m.muscles.end(), [](const muscle& a, const muscle& b) { return a.id < b.id; });
  }

 private:
  std::string_view text_;
  const model_limits& limits_;
  mutable std::vector<std::size_t> line_starts_;  // offsets just after each newline, once needed
  mutable bool lines_indexed_ = false;
  std::map<int, int> mass_index_;  // Mass#n -> index in model::masses
  std::set<int> node_ids_;
};

bool looks_like_html(std::string_view text) {
  std::string head;
  for (char c : text.substr(0, 512)) head += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return head.find("<!doctype html") != std::string::npos || head.find("<html") != std::string::npos;
}

}  // namespace

tl::expected<model, load_error> load_model(std::string_view xml, const model_limits& limits) {
  if (xml.size() > limits.max_file_bytes)
    return tl::unexpected(load_error{"", "file is " + std::to_string(xml.size()) +
                                             " bytes; the limit is " + std::to_string(limits.max_file_bytes)});
  if (looks_like_html(xml))
    return tl::unexpected(load_error{"line 1", "this is an HTML web page, not a SodaConstructor model "
                                               "(a download that returned a page instead of the model?)"});
  if (const auto bad = first_invalid_utf8(xml); bad != std::string_view::npos) {
    const auto line = 1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
    return tl::unexpected(load_error{"line " + std::to_string(line),
                                     "the file is not valid UTF-8 text (" + describe_invalid_utf8(xml) +
                                         "); save it as UTF-8"});
  }
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
  reader r(xml, limits);
  if (!parsed) {
    const auto end = xml.begin() + std::min<std::ptrdiff_t>(parsed.offset, std::ssize(xml));
    return tl::unexpected(load_error{"line " + std::to_string(1 + std::count(xml.begin(), end, '\n')),
                                     std::string("not well-formed XML: ") + parsed.description()});
  }
  try {
    return r.read(doc);
  } catch (const failure& f) {
    return tl::unexpected(f.error);
  }
}

namespace {

std::string format_double(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // Java's style: 55.0
  return s;
}

// pugixml's default parse drops text that is only whitespace and turns a literal
// CR into LF, so neither would survive a reload: a leading whitespace character
// and every CR go out as character references (found by fuzz/).
std::string escape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\r': out += "&#13;"; break;
      case ' ':
      case '\t':
      case '\n':
        if (i == 0)
          out += "&#" + std::to_string(static_cast<int>(c)) + ";";
        else
          out += c;
        break;
      default: out += c;
    }
  }
  return out;
}

class writer {
 public:
  void open(const std::string& tag) { line(tag); ++depth_; }
  void close(const std::string& tag) { --depth_; line(tag); }
  void line(const std::string& s) { out_.append(2 * depth_, ' ').append(s).append("\n"); }
  void field_value(const char* name, const std::string& type, const std::string& value) {
    open(std::string("<field name=\"") + name + "\">");
    line("<" + type + ">" + value + "</" + type + ">");
    close("</field>");
  }
  void field_double(const char* name, double v) { field_value(name, "double", format_double(v)); }
  void field_string(const char* name, const std::string& s) {
    open(std::string("<field name=\"") + name + "\">");
    line(s.empty() ? "<string />" : "<string>" + escape(s) + "</string>");
    close("</field>");
  }
  void field_ref(const char* name, int mass_id) {
    open(std::string("<field name=\"") + name + "\">");
    line("<ref refid=\"Mass#" + std::to_string(mass_id) + "\" />");
    close("</field>");
  }
  void open_object(const std::string& id, const char* type) {
    open("<object id=\"" + id + "\" type=\"" + type_prefix + type + "\">");
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
  std::size_t depth_ = 0;
};

}  // namespace

std::string export_model(const model& m) {
  writer w;
  w.line("<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
  w.open(std::string("<object id=\"ConstructorApplication#1\" type=\"") + application_type + "\">");
  w.open("<field name=\"model\">");
  w.open_object("Model#1", "Model");
  w.field_value("autoReverse", "boolean", m.auto_reverse ? "true" : "false");
  w.field_string("comment", m.comment);
  w.field_double("friction", m.friction);
  w.field_double("gravity", m.gravity);
  w.field_value("gravityDirection", "int", std::to_string(m.gravity_direction));
  w.field_value("height", "int", std::to_string(m.height));
  w.open("<field name=\"metadata\">");
  w.open_object("Metadata#1", "Metadata");
  w.open("<field name=\"pairs\">");
  w.line("<list class=\"java.util.Vector\" />");
  w.close("</field>");
  w.close("</object>");
  w.close("</field>");
  w.field_string("name", m.name);
  w.open("<field name=\"nodes\">");
  w.open("<list class=\"java.util.Vector\">");
  for (const mass& p : m.masses) {
    w.open_object("Mass#" + std::to_string(p.id), "Mass");
    w.field_double("vx", p.vx);
    w.field_double("vy", p.vy);
    w.field_double("x", p.x);
    w.field_double("y", p.y);
    w.close("</object>");
  }
  for (const fixed_node& p : m.nodes) {
    w.open_object("Node#" + std::to_string(p.id), "Node");
    w.field_double("x", p.x);
    w.field_double("y", p.y);
    w.close("</object>");
  }
  w.close("</list>");
  w.close("</field>");
  w.open("<field name=\"springs\">");
  w.open("<list class=\"java.util.Vector\">");
  for (const spring& s : m.springs) {
    w.open_object("Spring#" + std::to_string(s.id), "Spring");
    w.field_ref("a", m.masses[s.a].id);
    w.field_ref("b", m.masses[s.b].id);
    w.field_double("restLength", s.rest_length);
    w.close("</object>");
  }
  for (const muscle& s : m.muscles) {
    w.open_object("Muscle#" + std::to_string(s.id), "Muscle");
    w.field_ref("a", m.masses[s.a].id);
    w.field_double("amplitude", s.amplitude);
    w.field_ref("b", m.masses[s.b].id);
    w.field_double("phase", s.phase);
    w.field_double("restLength", s.rest_length);
    w.close("</object>");
  }
  w.close("</list>");
  w.close("</field>");
  w.field_double("springyness", m.springyness);
  w.field_double("surfaceFriction", m.surface_friction);
  w.field_double("surfaceReflection", m.surface_reflection);
  w.open("<field name=\"wave\">");
  w.open_object("Wave#1", "Wave");
  w.field_double("amplitude", m.wave_.amplitude);
  w.field_string("direction", m.wave_.direction);
  w.field_double("phase", m.wave_.phase);
  w.field_double("speed", m.wave_.speed);
  w.close("</object>");
  w.close("</field>");
  w.field_value("width", "int", std::to_string(m.width));
  w.close("</object>");
  w.close("</field>");
  w.close("</object>");
  return w.take();
}

}  // namespace soda
