// Units: one SVG user unit is one physics px, so the picture keeps the
// models' proportions; the viewBox is fitted to what is drawn. Numbers are
// written with std::to_chars, which ignores the locale.
#include "replay_svg.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <span>
#include <tuple>

namespace soda::cli {

namespace {

constexpr const char* left_colour = "#1f5fbf";
constexpr const char* right_colour = "#c8321e";

std::string num(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  std::string s(buf, ec == std::errc{} ? end : buf);
  // Trim "12.50" to "12.5" and "3.00" to "3": the files are mostly numbers.
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

// Text content and attribute values; C0 controls are not allowed in XML 1.0.
std::string escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
    }
  }
  return out;
}

struct extent {
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
  bool empty = true;
  void grow(double x, double y) {
    if (empty) {
      min_x = max_x = x;
      min_y = max_y = y;
      empty = false;
      return;
    }
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  }
  void grow(const body_view& b) {
    for (std::size_t i = 0; i < b.x.size(); ++i) grow(b.x[i], b.y[i]);
  }
};

std::string display_name(const replay_side& s, const char* fallback) {
  return escape(s.name.empty() ? fallback : s.name);
}

void draw_body(std::string& out, const replay_side& side, const body_view& b, const char* colour) {
  out += "<g stroke=\"";
  out += colour;
  out += "\" fill=\"";
  out += colour;
  out += "\">\n";
  for (const replay_link& l : side.links) {
    const auto a = static_cast<std::size_t>(l.a), c = static_cast<std::size_t>(l.b);
    out += "<line x1=\"" + num(b.x[a]) + "\" y1=\"" + num(-b.y[a]) + "\" x2=\"" + num(b.x[c]) +
           "\" y2=\"" + num(-b.y[c]) + "\"";
    out += l.is_muscle ? " stroke-width=\"2\" stroke-dasharray=\"4 2\"/>\n" : " stroke-width=\"0.8\"/>\n";
  }
  for (std::size_t i = 0; i < b.x.size(); ++i)
    out += "<circle cx=\"" + num(b.x[i]) + "\" cy=\"" + num(-b.y[i]) + "\" r=\"1.6\" stroke=\"none\"/>\n";
  out += "</g>\n";
}

void draw_frame(std::string& out, const replay& r, int f, double opacity) {
  const frame_view v = r.at(f);
  out += "<g id=\"frame-" + std::to_string(f) + "\" opacity=\"" + num(opacity) + "\">\n";
  draw_body(out, r.header.left, v.left, left_colour);
  draw_body(out, r.header.right, v.right, right_colour);
  out += "</g>\n";
}

// Sans-serif text is about 0.6 em per character; good enough to leave room.
double text_width(std::string_view s, double font) {
  const auto chars = std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xc0) != 0x80; });
  return 0.6 * font * static_cast<double>(chars);
}

std::string turned(const replay_side& s) {
  return s.mirrored ? " (mirrored)" : s.inverted ? " (inverted)" : "";
}

std::string outcome(const replay& r, const std::string& left, const std::string& right) {
  if (r.result.result == winner::draw) return "draw (score " + std::to_string(r.result.score) + ")";
  const std::string who = r.result.result == winner::left ? left : right;
  return who + " wins by " + std::to_string(std::abs(static_cast<long long>(r.result.score)));
}

}  // namespace

std::string render_replay_svg(const replay& r) {
  const replay_header& h = r.header;
  const int last = h.frames;
  const int faded = r.result.contact ? r.result.contact->frame : 0;
  const std::string left = display_name(h.left, "left");
  const std::string right = display_name(h.right, "right");

  extent e;
  for (const int f : {faded, last}) {
    const frame_view v = r.at(f);
    e.grow(v.left);
    e.grow(v.right);
  }
  e.grow(e.empty ? 0.0 : e.min_x, 0.0);  // the ground is always in the picture
  if (r.result.contact) e.grow(r.result.contact->x, 0.0);

  const double size = std::max({e.max_x - e.min_x, e.max_y - e.min_y, 100.0});
  const double margin = 0.06 * size;
  const double font = std::max(10.0, size / 45);
  const double line = 1.4 * font;
  const double gap = font / 2;

  // The name labels go under the ground, centred below each model's final
  // box, pushed apart when the models end up too close for both.
  const frame_view end = r.at(last);
  extent el, er;
  el.grow(end.left);
  er.grow(end.right);
  double at_l = el.empty ? e.min_x : (el.min_x + el.max_x) / 2;
  double at_r = er.empty ? e.max_x : (er.min_x + er.max_x) / 2;
  const double w_l = text_width(h.left.name.empty() ? "left" : h.left.name, font);
  const double w_r = text_width(h.right.name.empty() ? "right" : h.right.name, font);
  double& first = at_l <= at_r ? at_l : at_r;
  double& second = at_l <= at_r ? at_r : at_l;
  const double need = (w_l + w_r) / 2 + gap;
  if (second - first < need) {
    const double mid = (first + second) / 2;
    first = mid - need / 2;
    second = mid + need / 2;
  }
  e.grow(std::min(at_l - w_l / 2, at_r - w_r / 2), 0.0);
  e.grow(std::max(at_l + w_l / 2, at_r + w_r / 2), 0.0);

  const std::string title = "<tspan fill=\"" + std::string(left_colour) + "\">" + left + turned(h.left) +
                            "</tspan> vs <tspan fill=\"" + right_colour + "\">" + right + turned(h.right) +
                            "</tspan> \xe2\x80\x94 " + escape(h.ruleset) + ", " + std::to_string(h.seconds) +
                            " s";
  const std::string result = outcome(r, left, right);
  const std::string contact =
      (r.result.contact ? "first contact at frame " + std::to_string(r.result.contact->frame) + ", x = " +
                              num(r.result.contact->x) + " (faded: that frame)"
                        : std::string("no contact (faded: the start)")) +
      "; solid: frame " + std::to_string(last);
  const double text_w =
      std::max({text_width(h.left.name + h.right.name + turned(h.left) + turned(h.right) + h.ruleset, font) +
                    text_width(" vs  - , 600 s", font),
                text_width(result, font), text_width(contact, font)});

  const double vb_x = e.min_x - margin;
  const double vb_y = -e.max_y - margin - 3 * line;
  const double vb_w = std::max(e.max_x - e.min_x + 2 * margin, text_w + margin);
  const double bottom = -std::min(e.min_y, 0.0) + line + margin / 2;
  const double vb_h = bottom - vb_y;

  std::string out;
  out.reserve(64 * (h.left.links.size() + h.right.links.size() + h.stride()) + 4096);
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + num(vb_x) + " " + num(vb_y) + " " +
         num(vb_w) + " " + num(vb_h) + "\" width=\"" + num(std::min(vb_w * 2, 1600.0)) + "\">\n";
  out += "<title>" + left + " vs " + right + "</title>\n";
  out += "<rect x=\"" + num(vb_x) + "\" y=\"" + num(vb_y) + "\" width=\"" + num(vb_w) + "\" height=\"" +
         num(vb_h) + "\" fill=\"#ffffff\"/>\n";
  out += "<rect x=\"" + num(vb_x) + "\" y=\"0\" width=\"" + num(vb_w) + "\" height=\"" + num(bottom) +
         "\" fill=\"#eeeae2\"/>\n";
  out += "<line id=\"ground\" x1=\"" + num(vb_x) + "\" y1=\"0\" x2=\"" + num(vb_x + vb_w) +
         "\" y2=\"0\" stroke=\"#6b6256\" stroke-width=\"1.2\"/>\n";
  if (r.result.contact)
    out += "<line id=\"first-contact\" x1=\"" + num(r.result.contact->x) + "\" y1=\"0\" x2=\"" +
           num(r.result.contact->x) + "\" y2=\"" + num(-e.max_y - margin / 2) +
           "\" stroke=\"#444\" stroke-width=\"0.8\" stroke-dasharray=\"6 4\"/>\n";

  draw_frame(out, r, faded, 0.25);
  draw_frame(out, r, last, 1.0);

  const std::string text_attrs = "font-family=\"sans-serif\" font-size=\"" + num(font) + "\"";
  const double tx = vb_x + margin / 2;
  const double ty = vb_y + line;
  out += "<text x=\"" + num(tx) + "\" y=\"" + num(ty) + "\" " + text_attrs + ">" + title + "</text>\n";
  out += "<text id=\"result\" x=\"" + num(tx) + "\" y=\"" + num(ty + line) + "\" " + text_attrs +
         " font-weight=\"bold\">" + result + "</text>\n";
  out += "<text x=\"" + num(tx) + "\" y=\"" + num(ty + 2 * line) + "\" " + text_attrs + " fill=\"#555\">" +
         contact + "</text>\n";
  for (const auto& [x, colour, name] : {std::tuple{at_l, left_colour, &left}, {at_r, right_colour, &right}})
    out += "<text x=\"" + num(x) + "\" y=\"" + num(line) + "\" " + text_attrs +
           " text-anchor=\"middle\" fill=\"" + colour + "\">" + *name + "</text>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace soda::cli
