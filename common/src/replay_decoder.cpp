// Reading replays (docs/replay-format.md). Every field is range-checked as it
// is read; a failure names the field and the byte offset (from the start of
// the input the caller handed over) and leaves a stream decoder as it was.
// Files are checked in the order that gives the most useful message: magic,
// version, completeness (end marker), checksum, then structure.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include <xxhash.h>

#include "replay_wire.hpp"
#include "soda/replay.hpp"

namespace soda {

namespace w = replay_wire;

namespace {

struct failure {
  replay_error error;
};

[[noreturn]] void fail(replay_errc code, std::size_t offset, std::string message) {
  throw failure{{code, offset, std::move(message)}};
}

std::string hex64(std::uint64_t v) {
  char s[19];
  std::snprintf(s, sizeof s, "0x%016llx", static_cast<unsigned long long>(v));
  return s;
}

// A field's name for messages, made into a string only when a message is
// needed: the frame records are hundreds of thousands of fields.
class field {
 public:
  field(const char* name) : name_(name) {}
  field(const std::string& name) : name_(name) {}
  field(std::string_view name, std::size_t index) : name_(name), index_(index) {}

  std::string str() const {
    return index_ == npos ? std::string(name_) : std::string(name_) + " " + std::to_string(index_);
  }
  friend std::string operator+(const field& f, std::string_view tail) { return f.str().append(tail); }
  friend std::string operator+(std::string_view head, const field& f) {
    return std::string(head).append(f.str());
  }

 private:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::string_view name_;
  std::size_t index_ = npos;
};

// Reads fields from `bytes`, which start at `base` in the caller's input.
class reader {
 public:
  reader(std::span<const std::uint8_t> bytes, std::size_t base) : bytes_(bytes), base_(base) {}

  std::size_t offset() const { return base_ + pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }

  [[noreturn]] void fail_here(replay_errc code, const std::string& message) const {
    fail(code, offset(), message);
  }

  void need(std::size_t n, const field& what) const {
    if (remaining() < n)
      fail_here(replay_errc::truncated, "truncated: " + what + " needs " + std::to_string(n) +
                                            " bytes, " + std::to_string(remaining()) + " left");
  }

  std::uint8_t u8(const field& what) {
    need(1, what);
    return bytes_[pos_++];
  }

  template <typename T>
  T le(const field& what) {
    need(sizeof(T), what);
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v = static_cast<T>(v | T{bytes_[pos_ + i]} << (8 * i));
    pos_ += sizeof(T);
    return v;
  }

  double f64(const field& what) { return std::bit_cast<double>(le<std::uint64_t>(what)); }

  double finite_f64(const field& what) {
    const std::size_t at = offset();
    const double v = f64(what);
    if (!std::isfinite(v)) fail(replay_errc::out_of_range, at, what + " is not finite");
    return v;
  }

  std::uint64_t varint(const field& what) {
    const std::size_t at = offset();
    std::uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      if (remaining() == 0)
        fail_here(replay_errc::truncated, "truncated: " + what + " (a varint) is cut off");
      const std::uint8_t b = bytes_[pos_++];
      const std::uint64_t bits = b & 0x7f;
      if (shift == 63 && bits > 1)
        fail(replay_errc::out_of_range, at, what + ": varint does not fit in 64 bits");
      v |= bits << shift;
      if (!(b & 0x80)) {
        if (b == 0 && shift > 0)
          fail(replay_errc::malformed, at, what + ": varint is not in its shortest form");
        return v;
      }
      if (shift == 63) fail(replay_errc::out_of_range, at, what + ": varint is longer than 10 bytes");
    }
  }

  std::uint64_t varint(const field& what, std::uint64_t lo, std::uint64_t hi) {
    const std::size_t at = offset();
    const std::uint64_t v = varint(what);
    if (v < lo || v > hi)
      fail(replay_errc::out_of_range, at,
           what + " = " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
               std::to_string(hi));
    return v;
  }

  int small(const field& what, std::uint64_t lo, std::uint64_t hi) {
    return static_cast<int>(varint(what, lo, hi));
  }

  std::int64_t zigzag(const field& what) { return w::unzigzag(varint(what)); }

  // An absolute quantized position.
  std::int64_t position(const field& what) {
    const std::size_t at = offset();
    const std::int64_t q = zigzag(what);
    if (q < -replay_max_abs_quantized || q > replay_max_abs_quantized)
      fail(replay_errc::out_of_range, at,
           what + " = " + std::to_string(q) + " units is beyond +-2^48");
    return q;
  }

  bool flag(const field& what) {
    const std::size_t at = offset();
    const std::uint8_t v = u8(what);
    if (v > 1) fail(replay_errc::out_of_range, at, what + " = " + std::to_string(v) + " is not 0 or 1");
    return v == 1;
  }

  std::string string(const field& what) {
    const auto n = static_cast<std::size_t>(varint(what + " length", 0, w::max_name_bytes));
    need(n, what);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }

  std::span<const std::uint8_t> take(std::size_t n, const field& what) {
    need(n, what);
    const auto s = bytes_.subspan(pos_, n);
    pos_ += n;
    return s;
  }

  void expect_end(const field& what) const {
    if (remaining() != 0)
      fail_here(replay_errc::malformed, what + " has " + std::to_string(remaining()) +
                                            " bytes more than its fields take");
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t base_;
  std::size_t pos_ = 0;
};

// Checks magic and version; returns the header body's length.
std::size_t header_body_length(std::span<const std::uint8_t> bytes) {
  const std::size_t n = std::min(bytes.size(), replay_magic.size());
  if (!std::equal(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n), replay_magic.begin())) {
    std::string seen;
    for (std::size_t i = 0; i < n; ++i) {
      char b[4];
      std::snprintf(b, sizeof b, "%02x ", bytes[i]);
      seen += b;
    }
    fail(replay_errc::bad_magic, 0,
         "not a SodaSumo replay: it starts with " + seen + "instead of \"SSRP\" (53 53 52 50)");
  }
  reader r(bytes, 0);
  r.take(replay_magic.size(), "the magic");
  const std::uint16_t version = r.le<std::uint16_t>("the format version");
  if (version != replay_format_version)
    fail(replay_errc::unsupported_version, 4,
         "replay format version " + std::to_string(version) + " is not supported (this decoder reads version " +
             std::to_string(replay_format_version) + ")");
  return r.le<std::uint32_t>("the header length");
}

direction parse_direction_code(reader& r, const field& what) {
  const std::size_t at = r.offset();
  switch (r.u8(what)) {
    case 0:
      return direction::as_saved;
    case 1:
      return direction::inverted;
    case 2:
      return direction::automatic;
    case 3:
      return direction::mirrored;
  }
  fail(replay_errc::out_of_range, at,
       what + " is not 0 (as-saved), 1 (inverted), 2 (auto) or 3 (mirrored)");
}

replay_side parse_side(reader& r, const std::string& who) {
  replay_side s;
  s.name = r.string(who + ".name");
  s.dir = parse_direction_code(r, who + ".direction");
  const std::size_t flags_at = r.offset();
  const std::uint8_t flags = r.u8(who + ".flags");
  if (flags & ~(w::side_inverted | w::side_mirrored))
    fail(replay_errc::out_of_range, flags_at, who + ".flags has unknown bits set");
  s.inverted = flags & w::side_inverted;
  s.mirrored = flags & w::side_mirrored;
  s.masses = r.small(who + ".mass_count", 0, w::max_masses);
  const auto links = static_cast<std::size_t>(r.varint(who + ".link_count", 0, w::max_links));
  r.need(links * 3, who + "'s links");  // before reserving: each link takes at least 3 bytes
  s.links.reserve(links);
  if (links > 0 && s.masses == 0)
    r.fail_here(replay_errc::out_of_range, who + " has links but no masses");
  const auto last = static_cast<std::uint64_t>(s.masses) - 1;
  for (std::size_t i = 0; i < links; ++i) {
    const std::string l = who + ".links[" + std::to_string(i) + "]";
    replay_link link;
    link.a = r.small(l + ".a", 0, last);
    link.b = r.small(l + ".b", 0, last);
    if (link.a == link.b)
      r.fail_here(replay_errc::out_of_range, l + " joins mass " + std::to_string(link.a) + " to itself");
    link.is_muscle = r.flag(l + ".is_muscle");
    s.links.push_back(link);
  }
  return s;
}

replay_header parse_header(std::span<const std::uint8_t> message) {
  const std::size_t length = header_body_length(message);
  if (message.size() < w::header_prefix_size + length)
    fail(replay_errc::truncated, message.size(),
         "truncated: the header is " + std::to_string(w::header_prefix_size + length) +
             " bytes, only " + std::to_string(message.size()) + " are there");
  if (message.size() > w::header_prefix_size + length)
    fail(replay_errc::malformed, w::header_prefix_size + length,
         "the header message has bytes after the header");
  reader r(message.subspan(w::header_prefix_size), w::header_prefix_size);
  replay_header h;
  h.ruleset = r.string("ruleset");
  h.seconds = r.small("seconds", 0, w::max_frames);
  h.frames = r.small("frames", 0, w::max_frames);
  h.arena_width = r.finite_f64("arena_width");
  h.centre_x = r.finite_f64("centre_x");
  h.keyframe_interval = r.small("keyframe_interval", 1, w::max_keyframe_interval);
  const std::size_t at = r.offset();
  h.quantum_shift = r.u8("quantum_shift");
  if (h.quantum_shift > w::max_quantum_shift)
    fail(replay_errc::out_of_range, at,
         "quantum_shift = " + std::to_string(h.quantum_shift) + " is outside 0.." +
             std::to_string(w::max_quantum_shift));
  h.left = parse_side(r, "left");
  h.right = parse_side(r, "right");
  const std::size_t n = h.stride();
  r.need(n, "the start positions");
  h.start.reserve(n);
  for (std::size_t i = 0; i < n; ++i) h.start.push_back(r.position({"start position", i}));
  r.expect_end("the header");
  return h;
}

replay_result parse_trailer_body(reader& r, const replay_header& h) {
  replay_result t;
  const std::size_t at = r.offset();
  t.frames = r.small("trailer frames", 0, w::max_frames);
  if (t.frames != h.frames)
    fail(replay_errc::malformed, at,
         "the trailer says " + std::to_string(t.frames) + " frames, the header " +
             std::to_string(h.frames));
  const std::size_t score_at = r.offset();
  const std::int64_t score = r.zigzag("score");
  if (score < std::numeric_limits<int>::min() || score > std::numeric_limits<int>::max())
    fail(replay_errc::out_of_range, score_at, "score " + std::to_string(score) + " is not a 32-bit int");
  t.score = static_cast<int>(score);
  const std::size_t winner_at = r.offset();
  switch (r.u8("winner")) {
    case 0:
      t.result = winner::left;
      break;
    case 1:
      t.result = winner::right;
      break;
    case 2:
      t.result = winner::draw;
      break;
    default:
      fail(replay_errc::out_of_range, winner_at, "winner is not 0 (left), 1 (right) or 2 (draw)");
  }
  if (r.flag("has_contact")) {
    first_contact c;
    c.frame = r.small("contact frame", 1, static_cast<std::uint64_t>(h.frames));
    c.x = r.finite_f64("contact x");
    t.contact = c;
  }
  t.trajectory_hash = r.le<std::uint64_t>("trajectory_hash");
  t.tunnelled = r.small("tunnelled", 0, static_cast<std::uint64_t>(std::numeric_limits<int>::max()));
  t.saturated = r.varint("saturated", 0, static_cast<std::uint64_t>(h.frames + 1) * h.stride());
  return t;
}

struct record_frame {
  record_kind kind;
  std::span<const std::uint8_t> body;
  std::size_t body_offset;
};

// Splits one record (exactly) into kind and body.
record_frame split_record(std::span<const std::uint8_t> record, std::size_t base) {
  reader r(record, base);
  const auto kind = static_cast<record_kind>(r.u8("record kind"));
  const auto length = static_cast<std::size_t>(r.varint("record length", 0, UINT32_MAX));
  const std::size_t body_offset = r.offset();
  const auto body = r.take(length, "the record body");
  if (r.remaining() != 0)
    r.fail_here(replay_errc::malformed, "a record message has " + std::to_string(r.remaining()) +
                                            " bytes after its record");
  return {kind, body, body_offset};
}

// The boundary between the throwing helpers and the expected-returning API.
template <typename T>
replay_expected<T> guarded(auto&& body) {
  try {
    if constexpr (std::is_void_v<T>) {
      body();
      return {};
    } else {
      return body();
    }
  } catch (const failure& f) {
    return tl::unexpected(f.error);
  }
}

// What a whole file's layout says before its frame records are read.
struct file_layout {
  replay_stream_decoder start;  // holds the header
  replay_result result;
  std::vector<keyframe_entry> index;
  std::size_t records_offset = 0, trailer_offset = 0, index_offset = 0;
};

}  // namespace

std::string replay_error::to_string() const {
  return "byte " + std::to_string(offset) + ": " + message;
}

std::size_t replay_header::stride() const {
  return 2 * (static_cast<std::size_t>(left.masses) + static_cast<std::size_t>(right.masses));
}

frame_view replay::at(int f) const {
  if (f < 0 || f > header.frames)
    throw std::out_of_range("replay::at: frame " + std::to_string(f) + " is outside 0.." +
                            std::to_string(header.frames));
  const auto nl = static_cast<std::size_t>(header.left.masses);
  const auto nr = static_cast<std::size_t>(header.right.masses);
  const std::span<const double> all(positions.data() + static_cast<std::size_t>(f) * header.stride(),
                                    header.stride());
  return {f, {all.subspan(0, nl), all.subspan(nl, nl)}, {all.subspan(2 * nl, nr), all.subspan(2 * nl + nr, nr)}};
}

replay_expected<std::size_t> replay_header_size(std::span<const std::uint8_t> bytes) {
  return guarded<std::size_t>([&] { return w::header_prefix_size + header_body_length(bytes); });
}

replay_expected<std::size_t> replay_record_size(std::span<const std::uint8_t> bytes) {
  return guarded<std::size_t>([&] {
    reader r(bytes, 0);
    r.u8("record kind");
    const auto length = static_cast<std::size_t>(r.varint("record length", 0, UINT32_MAX));
    return r.offset() + length;
  });
}

replay_expected<void> replay_stream_decoder::accept_header(std::span<const std::uint8_t> message) {
  return guarded<void>([&] {
    if (has_header_) fail(replay_errc::malformed, 0, "a second header");
    header_ = parse_header(message);
    q_ = header_.start;
    frame_ = 0;
    result_.reset();
    has_header_ = true;
  });
}

replay_expected<record_kind> replay_stream_decoder::accept_record(std::span<const std::uint8_t> record) {
  return accept_record_at(record, 0);
}

replay_expected<record_kind> replay_stream_decoder::accept_record_at(
    std::span<const std::uint8_t> record, std::size_t base) {
  return guarded<record_kind>([&] {
    const record_frame rec = split_record(record, base);
    if (!has_header_) fail(replay_errc::malformed, base, "a record before the header");
    if (result_) fail(replay_errc::malformed, base, "a record after the trailer");
    reader r(rec.body, rec.body_offset);
    const auto kind_code = static_cast<std::uint8_t>(rec.kind);
    switch (rec.kind) {
      case record_kind::keyframe:
      case record_kind::delta: {
        const bool key = rec.kind == record_kind::keyframe;
        const std::size_t at = r.offset();
        const int f = r.small("frame", 1, static_cast<std::uint64_t>(header_.frames));
        if (key ? f <= frame_ : f != frame_ + 1)
          fail(replay_errc::malformed, at,
               std::string(key ? "a keyframe" : "a delta") + " for frame " + std::to_string(f) +
                   " after frame " + std::to_string(frame_));
        const std::size_t n = header_.stride();
        r.need(n, "the positions");
        next_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
          if (key) {
            next_[i] = r.position({"position", i});
            continue;
          }
          constexpr std::int64_t max_delta = 2 * replay_max_abs_quantized;
          const std::size_t value_at = r.offset();
          const std::int64_t d = r.zigzag({"delta", i});
          // The range check on d comes first: it keeps the sum from overflowing.
          if (d < -max_delta || d > max_delta || q_[i] + d < -replay_max_abs_quantized ||
              q_[i] + d > replay_max_abs_quantized)
            fail(replay_errc::out_of_range, value_at,
                 "delta " + std::to_string(i) + " = " + std::to_string(d) +
                     " takes the position beyond +-2^48 units");
          next_[i] = q_[i] + d;
        }
        r.expect_end(std::string(key ? "the keyframe" : "the delta") + " record");
        q_.swap(next_);
        frame_ = f;
        break;
      }
      case record_kind::trailer: {
        if (frame_ != header_.frames)
          fail(replay_errc::malformed, base, "the trailer after frame " + std::to_string(frame_) +
                                                 " of " + std::to_string(header_.frames));
        replay_result t = parse_trailer_body(r, header_);
        r.expect_end("the trailer record");
        result_ = std::move(t);
        break;
      }
      case record_kind::index:
        fail(replay_errc::malformed, base, "an index record inside the records");
      default:
        if (kind_code < 0x80)
          fail(replay_errc::malformed, base, "unknown record kind " + std::to_string(kind_code));
        break;  // optional: skipped
    }
    return rec.kind;
  });
}

void replay_stream_decoder::positions_into(std::vector<double>& out) const {
  for (const std::int64_t q : q_) out.push_back(std::ldexp(static_cast<double>(q), -header_.quantum_shift));
}

frame_positions replay_stream_decoder::positions() const {
  const auto nl = static_cast<std::ptrdiff_t>(header_.left.masses);
  const auto nr = static_cast<std::ptrdiff_t>(header_.right.masses);
  std::vector<double> all;
  all.reserve(q_.size());
  positions_into(all);
  const auto b = all.begin();
  return {frame_,
          {b, b + nl},
          {b + nl, b + 2 * nl},
          {b + 2 * nl, b + 2 * nl + nr},
          {b + 2 * nl + nr, b + 2 * nl + 2 * nr}};
}

namespace {

file_layout open_file(std::span<const std::uint8_t> file) {
  file_layout l;
  const std::size_t header_size = w::header_prefix_size + header_body_length(file);
  if (file.size() < header_size + w::footer_size ||
      !std::equal(w::end_marker.begin(), w::end_marker.end(), file.end() - 4))
    fail(replay_errc::truncated, file.size(),
         "truncated: the file does not end with the end marker \"SSRE\" (cut short, or not finished)");
  const std::size_t checksum_at = file.size() - 12;
  reader footer(file.subspan(file.size() - w::footer_size), file.size() - w::footer_size);
  l.index_offset = footer.le<std::uint32_t>("index offset");
  const std::uint64_t stored = footer.le<std::uint64_t>("checksum");
  const std::uint64_t actual = XXH64(file.data(), checksum_at, w::checksum_seed);
  if (stored != actual)
    fail(replay_errc::checksum_mismatch, checksum_at,
         "checksum mismatch: the file says " + hex64(stored) + ", its bytes hash to " + hex64(actual) +
             " (the file is corrupt)");

  if (auto h = l.start.accept_header(file.first(header_size)); !h) throw failure{h.error()};
  const replay_header& hd = l.start.header();
  l.records_offset = header_size;

  // Every frame record takes at least its kind, length, frame and one byte per value.
  const std::size_t min_records = static_cast<std::size_t>(hd.frames) * (3 + hd.stride());
  if (l.index_offset < l.records_offset || l.index_offset > checksum_at - 4)
    fail(replay_errc::out_of_range, checksum_at - 4, "the index offset points outside the records");
  if (l.index_offset - l.records_offset < min_records)
    fail(replay_errc::malformed, l.records_offset,
         "the records are " + std::to_string(l.index_offset - l.records_offset) + " bytes, too few for " +
             std::to_string(hd.frames) + " frames of " + std::to_string(hd.stride()) + " values");

  const auto index_bytes = file.subspan(l.index_offset, checksum_at - 4 - l.index_offset);
  const record_frame index = split_record(index_bytes, l.index_offset);
  if (index.kind != record_kind::index)
    fail(replay_errc::malformed, l.index_offset, "the index offset does not point at an index record");
  reader r(index.body, index.body_offset);
  l.trailer_offset = static_cast<std::size_t>(r.varint("trailer offset", l.records_offset, l.index_offset - 1));
  const std::size_t n = hd.frames / hd.keyframe_interval;
  const std::size_t count_at = r.offset();
  if (r.varint("keyframe count") != n)
    fail(replay_errc::malformed, count_at,
         "the index must list " + std::to_string(n) + " keyframes (every frame divisible by " +
             std::to_string(hd.keyframe_interval) + ")");
  std::size_t last_offset = l.records_offset;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string e = "index entry " + std::to_string(i);
    const std::size_t at = r.offset();
    keyframe_entry k;
    k.frame = r.small(e + " frame", 0, w::max_frames);
    if (static_cast<std::size_t>(k.frame) != (i + 1) * static_cast<std::size_t>(hd.keyframe_interval))
      fail(replay_errc::malformed, at, e + " is for frame " + std::to_string(k.frame) + ", not " +
                                           std::to_string((i + 1) * static_cast<std::size_t>(hd.keyframe_interval)));
    k.offset = static_cast<std::size_t>(r.varint(e + " offset", last_offset, l.trailer_offset - 1));
    last_offset = k.offset + 1;
    l.index.push_back(k);
  }
  r.expect_end("the index record");

  const auto trailer_bytes = file.subspan(l.trailer_offset, l.index_offset - l.trailer_offset);
  const record_frame trailer = split_record(trailer_bytes, l.trailer_offset);
  if (trailer.kind != record_kind::trailer)
    fail(replay_errc::malformed, l.trailer_offset, "the trailer offset does not point at a trailer record");
  reader t(trailer.body, trailer.body_offset);
  l.result = parse_trailer_body(t, hd);
  t.expect_end("the trailer record");
  return l;
}

// The record at `pos`, which must end by `end` (the trailer).
std::span<const std::uint8_t> record_at(std::span<const std::uint8_t> file, std::size_t pos, std::size_t end) {
  if (pos >= end) fail(replay_errc::malformed, pos, "the frame records end early");
  const auto size = replay_record_size(file.subspan(pos, end - pos));
  if (!size) fail(size.error().code, pos + size.error().offset, size.error().message);
  if (*size > end - pos) fail(replay_errc::malformed, pos, "a record runs past the trailer");
  return file.subspan(pos, *size);
}

}  // namespace

replay_expected<replay_reader> replay_reader::open(std::span<const std::uint8_t> file) {
  return guarded<replay_reader>([&] {
    file_layout l = open_file(file);
    replay_reader rd;
    rd.file_ = file;
    rd.start_ = std::move(l.start);
    rd.result_ = l.result;
    rd.index_ = std::move(l.index);
    rd.records_offset_ = l.records_offset;
    rd.trailer_offset_ = l.trailer_offset;
    return rd;
  });
}

replay_expected<frame_positions> replay_reader::positions(int f) const {
  return guarded<frame_positions>([&] {
    const replay_header& h = header();
    if (f < 0 || f > h.frames)
      fail(replay_errc::out_of_range, 0,
           "frame " + std::to_string(f) + " is outside 0.." + std::to_string(h.frames));
    replay_stream_decoder d = start_;
    std::size_t pos = records_offset_;
    auto step = [&] {
      const auto record = record_at(file_, pos, trailer_offset_);
      const auto kind = d.accept_record_at(record, pos);
      if (!kind) throw failure{kind.error()};
      pos += record.size();
      return *kind;
    };
    // Frames before the first keyframe start from frame 0, in the header.
    if (const int k = f / h.keyframe_interval; k > 0) {
      const keyframe_entry& e = index_[static_cast<std::size_t>(k - 1)];
      pos = e.offset;
      if (step() != record_kind::keyframe || d.frame() != e.frame)
        fail(replay_errc::malformed, e.offset, "the index entry for frame " + std::to_string(e.frame) +
                                                   " does not point at its keyframe");
    }
    while (d.frame() != f) step();
    return d.positions();
  });
}

replay_expected<replay> decode_replay(std::span<const std::uint8_t> file) {
  return guarded<replay>([&] {
    file_layout l = open_file(file);
    replay out;
    replay_stream_decoder& d = l.start;
    out.header = d.header();
    const replay_header& h = out.header;
    out.positions.reserve(static_cast<std::size_t>(h.frames + 1) * h.stride());
    d.positions_into(out.positions);
    std::size_t pos = l.records_offset;
    std::size_t next_key = 0;
    while (pos < l.trailer_offset) {
      const auto record = record_at(file, pos, l.trailer_offset);
      const int expected = d.frame() + 1;
      const auto kind = d.accept_record_at(record, pos);
      if (!kind) throw failure{kind.error()};
      if (*kind == record_kind::keyframe || *kind == record_kind::delta) {
        if (d.frame() != expected)
          fail(replay_errc::malformed, pos, "the record for frame " + std::to_string(d.frame()) +
                                                " where frame " + std::to_string(expected) + " belongs");
        const bool should_be_key = d.frame() % h.keyframe_interval == 0;
        if ((*kind == record_kind::keyframe) != should_be_key)
          fail(replay_errc::malformed, pos,
               "frame " + std::to_string(d.frame()) + " must be a " +
                   (should_be_key ? "keyframe" : "delta") + " (keyframe interval " +
                   std::to_string(h.keyframe_interval) + ")");
        if (should_be_key && (next_key >= l.index.size() || l.index[next_key].offset != pos))
          fail(replay_errc::malformed, pos,
               "the index does not point at the keyframe for frame " + std::to_string(d.frame()));
        next_key += should_be_key;
        d.positions_into(out.positions);
      }
      pos += record.size();
    }
    if (d.frame() != h.frames)
      fail(replay_errc::malformed, l.trailer_offset,
           "the records end at frame " + std::to_string(d.frame()) + " of " + std::to_string(h.frames));
    out.result = l.result;
    out.index = std::move(l.index);
    return out;
  });
}

}  // namespace soda
