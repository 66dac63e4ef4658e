// Writing replays (docs/replay-format.md). Positions are quantized once, when
// they arrive; deltas are taken between those integers, never between doubles,
// so a decoder that adds them up lands on exactly the encoder's integers.
// A record's length precedes its body, so each body is built in a scratch
// buffer first.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <xxhash.h>

#include "replay_wire.hpp"
#include "soda/replay.hpp"

namespace soda {

namespace w = replay_wire;

namespace {

// Round to nearest (halves away from zero): error at most half a unit.
// Out-of-range values and NaN are clamped, and counted so the trailer can say so.
std::int64_t quantize(double v, int shift, std::uint64_t& saturated) {
  const double scaled = std::ldexp(v, shift);
  constexpr auto max = static_cast<double>(replay_max_abs_quantized);
  if (!(scaled >= -max && scaled <= max)) {
    ++saturated;
    return scaled > 0 ? replay_max_abs_quantized : scaled < 0 ? -replay_max_abs_quantized : 0;
  }
  return std::llround(scaled);
}

void quantize_into(const body_view& left, const body_view& right, int shift,
                   std::vector<std::int64_t>& out, std::uint64_t& saturated) {
  out.clear();
  for (const auto* values : {&left.x, &left.y, &right.x, &right.y})
    for (const double v : *values) out.push_back(quantize(v, shift, saturated));
}

replay_side side_of(const model& m, direction dir, const side_result& turned) {
  replay_side s{turned.name, dir, turned.inverted, turned.mirrored,
                static_cast<int>(m.masses.size()), {}};
  s.links.reserve(m.springs.size() + m.muscles.size());
  for (const spring& l : m.springs) s.links.push_back({l.a, l.b, false});
  for (const muscle& l : m.muscles) s.links.push_back({l.a, l.b, true});
  return s;
}

void put_side(std::vector<std::uint8_t>& out, const replay_side& s) {
  w::put_string(out, s.name);
  w::put_u8(out, w::direction_code(s.dir));
  w::put_u8(out, static_cast<std::uint8_t>((s.inverted ? w::side_inverted : 0) |
                                           (s.mirrored ? w::side_mirrored : 0)));
  w::put_varint(out, static_cast<std::uint64_t>(s.masses));
  w::put_varint(out, s.links.size());
  for (const replay_link& l : s.links) {
    w::put_varint(out, static_cast<std::uint64_t>(l.a));
    w::put_varint(out, static_cast<std::uint64_t>(l.b));
    w::put_u8(out, l.is_muscle ? 1 : 0);
  }
}

void put_record(std::vector<std::uint8_t>& out, record_kind kind,
                const std::vector<std::uint8_t>& body) {
  w::put_u8(out, static_cast<std::uint8_t>(kind));
  w::put_varint(out, body.size());
  out.insert(out.end(), body.begin(), body.end());
}

[[noreturn]] void refuse(const std::string& why) {
  throw std::invalid_argument("replay_encoder: " + why);
}

}  // namespace

replay_encoder::replay_encoder(const bout_setup& setup, int keyframe_interval) {
  if (!setup.left || !setup.right) refuse("the setup has no models");
  if (keyframe_interval < 1 || static_cast<std::uint64_t>(keyframe_interval) > w::max_keyframe_interval)
    refuse("keyframe interval " + std::to_string(keyframe_interval) + " is outside 1.." +
           std::to_string(w::max_keyframe_interval));
  const bout_settings& s = setup.settings;
  header_.ruleset = std::string(to_string(s.rules));
  header_.seconds = s.seconds;
  header_.frames = setup.frames;
  header_.arena_width = s.arena_width;
  header_.centre_x = setup.centre_x;
  header_.keyframe_interval = keyframe_interval;
  header_.left = side_of(*setup.left, s.left, setup.left_side);
  header_.right = side_of(*setup.right, s.right, setup.right_side);
  if (setup.left_start.x.size() != setup.left->masses.size() ||
      setup.right_start.x.size() != setup.right->masses.size())
    refuse("the start positions do not match the models");
  quantize_into(setup.left_start, setup.right_start, header_.quantum_shift, header_.start,
                saturated_);
  previous_ = header_.start;
}

void replay_encoder::append_header(std::vector<std::uint8_t>& out) const {
  std::vector<std::uint8_t> body;
  w::put_string(body, header_.ruleset);
  w::put_varint(body, static_cast<std::uint64_t>(header_.seconds));
  w::put_varint(body, static_cast<std::uint64_t>(header_.frames));
  w::put_f64(body, header_.arena_width);
  w::put_f64(body, header_.centre_x);
  w::put_varint(body, static_cast<std::uint64_t>(header_.keyframe_interval));
  w::put_u8(body, static_cast<std::uint8_t>(header_.quantum_shift));
  put_side(body, header_.left);
  put_side(body, header_.right);
  for (const std::int64_t q : header_.start) w::put_zigzag(body, q);

  out.insert(out.end(), replay_magic.begin(), replay_magic.end());
  w::put_le(out, header_.version);
  w::put_le(out, static_cast<std::uint32_t>(body.size()));
  out.insert(out.end(), body.begin(), body.end());
}

record_kind replay_encoder::append_frame(const frame_view& v, std::vector<std::uint8_t>& out) {
  if (v.frame != frame_ + 1 || v.frame > header_.frames)
    refuse("frame " + std::to_string(v.frame) + " after frame " + std::to_string(frame_) + " of " +
           std::to_string(header_.frames));
  if (v.left.x.size() != static_cast<std::size_t>(header_.left.masses) ||
      v.left.y.size() != v.left.x.size() ||
      v.right.x.size() != static_cast<std::size_t>(header_.right.masses) ||
      v.right.y.size() != v.right.x.size())
    refuse("frame " + std::to_string(v.frame) + " does not match the models' mass counts");

  quantize_into(v.left, v.right, header_.quantum_shift, current_, saturated_);
  const bool key = v.frame % header_.keyframe_interval == 0;
  body_.clear();
  w::put_varint(body_, static_cast<std::uint64_t>(v.frame));
  for (std::size_t i = 0; i < current_.size(); ++i)
    w::put_zigzag(body_, key ? current_[i] : current_[i] - previous_[i]);
  const record_kind kind = key ? record_kind::keyframe : record_kind::delta;
  put_record(out, kind, body_);
  previous_.swap(current_);
  frame_ = v.frame;
  return kind;
}

void append_keyframe_record(int frame, std::span<const std::int64_t> quantized,
                            std::vector<std::uint8_t>& out) {
  std::vector<std::uint8_t> body;
  w::put_varint(body, static_cast<std::uint64_t>(frame));
  for (const std::int64_t q : quantized) w::put_zigzag(body, q);
  put_record(out, record_kind::keyframe, body);
}

void replay_encoder::append_trailer(const bout_result& r, std::vector<std::uint8_t>& out) const {
  if (frame_ != header_.frames || r.frames != header_.frames)
    refuse("trailer after frame " + std::to_string(frame_) + " for a result of " +
           std::to_string(r.frames) + " frames; the header says " + std::to_string(header_.frames));
  std::vector<std::uint8_t> body;
  w::put_varint(body, static_cast<std::uint64_t>(r.frames));
  w::put_zigzag(body, r.score);
  w::put_u8(body, w::winner_code(r.result));
  w::put_u8(body, r.contact ? 1 : 0);
  if (r.contact) {
    w::put_varint(body, static_cast<std::uint64_t>(r.contact->frame));
    w::put_f64(body, r.contact->x);
  }
  w::put_le(body, r.trajectory_hash);
  w::put_varint(body, static_cast<std::uint64_t>(std::max(r.tunnelled, 0)));
  w::put_varint(body, saturated_);
  put_record(out, record_kind::trailer, body);
}

void replay_encoder::append_index_and_footer(std::size_t trailer_offset,
                                             std::span<const keyframe_entry> keyframes,
                                             std::vector<std::uint8_t>& file) {
  const std::size_t index_offset = file.size();
  std::vector<std::uint8_t> body;
  w::put_varint(body, trailer_offset);
  w::put_varint(body, keyframes.size());
  for (const keyframe_entry& k : keyframes) {
    w::put_varint(body, static_cast<std::uint64_t>(k.frame));
    w::put_varint(body, k.offset);
  }
  put_record(file, record_kind::index, body);
  if (index_offset > UINT32_MAX || file.size() + w::footer_size > UINT32_MAX)
    throw std::length_error("replay_encoder: a replay file is limited to 4 GiB");
  w::put_le(file, static_cast<std::uint32_t>(index_offset));
  w::put_le(file, static_cast<std::uint64_t>(XXH64(file.data(), file.size(), w::checksum_seed)));
  file.insert(file.end(), w::end_marker.begin(), w::end_marker.end());
}

replay_recorder::replay_recorder(int keyframe_interval) : keyframe_interval_(keyframe_interval) {}

void replay_recorder::begin(const bout_setup& setup) {
  encoder_.emplace(setup, keyframe_interval_);
  bytes_.clear();
  keyframes_.clear();
  complete_ = false;
  // About two bytes per value per frame in practice.
  bytes_.reserve(static_cast<std::size_t>(setup.frames + 1) * 2 * encoder_->header().stride());
  encoder_->append_header(bytes_);
}

void replay_recorder::frame(const frame_view& v) {
  if (!encoder_) throw std::logic_error("replay_recorder: frame() before begin()");
  const std::size_t offset = bytes_.size();
  if (encoder_->append_frame(v, bytes_) == record_kind::keyframe)
    keyframes_.push_back({v.frame, offset});
}

void replay_recorder::end(const bout_result& r) {
  if (!encoder_) throw std::logic_error("replay_recorder: end() before begin()");
  const std::size_t trailer_offset = bytes_.size();
  encoder_->append_trailer(r, bytes_);
  replay_encoder::append_index_and_footer(trailer_offset, keyframes_, bytes_);
  complete_ = true;
}

}  // namespace soda
