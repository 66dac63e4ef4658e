// The SodaSumo replay format (byte-level spec: docs/replay-format.md).
//
// A replay is a header (the models' names and topology, the settings, frame 0),
// one self-contained record per frame 1..frames, a trailer with the result, a
// keyframe index and an XXH64 checksum. Positions are stored as integers in
// units of 2^-quantum_shift px (1/256 px; error at most 1/512 px), quantized
// first and delta-coded as integers, so every decoder gets the same numbers and
// nothing drifts over a bout. Position arrays always run left x, left y,
// right x, right y, each indexed like model::masses.
//
// No I/O: bytes in, bytes out. Objects are not thread-safe; separate objects
// are independent.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "soda/bout.hpp"
#include "soda/frame_sink.hpp"

namespace soda {

inline constexpr std::array<std::uint8_t, 4> replay_magic = {'S', 'S', 'R', 'P'};
inline constexpr std::uint16_t replay_format_version = 1;
inline constexpr int default_keyframe_interval = frames_per_second;  // one second
inline constexpr int default_quantum_shift = 8;                      // 1/256 px
// Every decoded position is within this of the engine's (for the default step).
inline constexpr double replay_max_error = 1.0 / 512;
// Bound on |quantized position|: keeps deltas (2^49) and their zigzag codes
// (2^50) exact in a JavaScript Number. Larger positions are saturated.
inline constexpr std::int64_t replay_max_abs_quantized = std::int64_t{1} << 48;

enum class record_kind : std::uint8_t {
  keyframe = 1,  // absolute positions
  delta = 2,     // differences from the previous frame
  trailer = 3,   // the result
  index = 4,     // file only: keyframe offsets
  // 0x80..0xff: optional records, skipped by decoders that do not know them
};

enum class replay_errc {
  bad_magic,
  unsupported_version,
  truncated,
  checksum_mismatch,
  out_of_range,  // a value outside its documented range
  malformed,     // inconsistent structure: lengths, record order, index
};

struct replay_error {
  replay_errc code = replay_errc::malformed;
  std::size_t offset = 0;  // of the offending byte, from the start of the input
  std::string message;
  std::string to_string() const;
};

template <typename T>
using replay_expected = tl::expected<T, replay_error>;

struct replay_link {
  int a = 0, b = 0;  // mass indices
  bool is_muscle = false;
  bool operator==(const replay_link&) const = default;
};

struct replay_side {
  std::string name;
  direction dir = direction::automatic;  // as requested in the settings
  bool inverted = false;                 // as resolved: the muscle clock runs backwards
  bool mirrored = false;                 // as resolved: reflected x -> -x before placement
  int masses = 0;
  std::vector<replay_link> links;  // springs first, then muscles
  bool flipped() const { return inverted || mirrored; }
  bool operator==(const replay_side&) const = default;
};

struct replay_header {
  std::uint16_t version = replay_format_version;
  std::string ruleset;  // by name, so a viewer can show rule sets it does not know
  int seconds = 0;
  int frames = 0;  // records run over frames 1..frames
  double arena_width = 0;
  double centre_x = 0;  // the arena's centre in the positions' coordinates
  int keyframe_interval = default_keyframe_interval;  // frame f is a keyframe iff f % N == 0
  int quantum_shift = default_quantum_shift;
  replay_side left, right;
  std::vector<std::int64_t> start;  // quantized frame 0 (placed, before frame 1)

  std::size_t stride() const;  // values per frame: 2 * (left masses + right masses)
  bool operator==(const replay_header&) const = default;
};

struct replay_result {
  int frames = 0;
  int score = 0;
  winner result = winner::draw;
  std::optional<first_contact> contact;
  std::uint64_t trajectory_hash = 0;  // the engine's, over the unquantized doubles
  int tunnelled = 0;                  // crossings left uncorrected (bout_result::tunnelled)
  std::uint64_t saturated = 0;        // values clamped to +-replay_max_abs_quantized (or NaN)
  bool operator==(const replay_result&) const = default;
};

struct keyframe_entry {
  int frame = 0;
  std::size_t offset = 0;  // of the record's kind byte, from the start of the file
  bool operator==(const keyframe_entry&) const = default;
};

// One frame's positions in px, each vector indexed like model::masses.
struct frame_positions {
  int frame = 0;
  std::vector<double> left_x, left_y, right_x, right_y;
  frame_view view() const { return {frame, {left_x, left_y}, {right_x, right_y}}; }
  bool operator==(const frame_positions&) const = default;
};

// A whole decoded replay.
struct replay {
  replay_header header;
  replay_result result;
  std::vector<keyframe_entry> index;
  std::vector<double> positions;  // frames 0..frames, each header.stride() values

  // Frame `f` in 0..header.frames; the view points into `positions`.
  frame_view at(int f) const;
};

// ---- Encoding -------------------------------------------------------------

// Writes the pieces of a replay; each append_* adds one self-contained
// message (the header, or one record) to `out`, so a live stream can send each
// as it comes. Frames must arrive in order 1, 2, ... with the setup's mass
// counts; violations throw std::invalid_argument.
class replay_encoder {
 public:
  // From a bout about to start (frame_sink::begin): the header, frame 0 quantized.
  explicit replay_encoder(const bout_setup& setup,
                          int keyframe_interval = default_keyframe_interval);

  const replay_header& header() const { return header_; }

  void append_header(std::vector<std::uint8_t>& out) const;
  // A keyframe if v.frame % keyframe_interval == 0, else a delta.
  record_kind append_frame(const frame_view& v, std::vector<std::uint8_t>& out);
  void append_trailer(const bout_result& r, std::vector<std::uint8_t>& out) const;
  // File only: the index record and the footer (checksum over all of `file`).
  static void append_index_and_footer(std::size_t trailer_offset,
                                      std::span<const keyframe_entry> keyframes,
                                      std::vector<std::uint8_t>& file);

  std::uint64_t saturated() const { return saturated_; }
  // The quantized positions of the last frame appended (frame 0 before any).
  std::span<const std::int64_t> last_quantized() const { return previous_; }

 private:
  replay_header header_;
  std::vector<std::int64_t> previous_;  // quantized positions of the last frame written
  std::vector<std::int64_t> current_;
  std::vector<std::uint8_t> body_;  // scratch: a record's body before its length is known
  int frame_ = 0;
  std::uint64_t saturated_ = 0;
};

// Records a whole bout as a replay file.
class replay_recorder : public frame_sink {
 public:
  explicit replay_recorder(int keyframe_interval = default_keyframe_interval);

  void begin(const bout_setup& setup) override;
  void frame(const frame_view& v) override;
  void end(const bout_result& r) override;

  // The file: complete once end() has run, the header and frames so far before.
  // begin() starts a new file, so one recorder can record bouts in turn.
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  bool complete() const { return complete_; }

 private:
  int keyframe_interval_;
  std::optional<replay_encoder> encoder_;
  std::vector<std::uint8_t> bytes_;
  std::vector<keyframe_entry> keyframes_;
  bool complete_ = false;
};

// A keyframe record for `frame` from quantized positions (record order). A
// live stream may hold a keyframe for any frame (section 8): a server sends
// one to a viewer who has to skip ahead.
void append_keyframe_record(int frame, std::span<const std::int64_t> quantized,
                            std::vector<std::uint8_t>& out);

// ---- Decoding -------------------------------------------------------------

// Size of the message at the start of `bytes`, from its length fields alone,
// for cutting a byte stream into messages. Fails with `truncated` if the
// length fields themselves are incomplete.
replay_expected<std::size_t> replay_header_size(std::span<const std::uint8_t> bytes);
replay_expected<std::size_t> replay_record_size(std::span<const std::uint8_t> bytes);

// Decodes a live stream: the header message, then one record per call. A late
// joiner may start at any keyframe; a delta must follow the frame before it.
class replay_stream_decoder {
 public:
  replay_expected<void> accept_header(std::span<const std::uint8_t> message);
  // Exactly one record. Returns its kind (optional records are skipped).
  replay_expected<record_kind> accept_record(std::span<const std::uint8_t> record);

  bool has_header() const { return has_header_; }
  const replay_header& header() const { return header_; }
  int frame() const { return frame_; }  // of positions(); 0 right after the header
  frame_positions positions() const;
  void positions_into(std::vector<double>& out) const;  // appends, record order
  const std::optional<replay_result>& result() const { return result_; }
  std::span<const std::int64_t> quantized() const { return q_; }  // of frame()

 private:
  friend class replay_reader;
  friend replay_expected<replay> decode_replay(std::span<const std::uint8_t> file);
  replay_expected<record_kind> accept_record_at(std::span<const std::uint8_t> record,
                                                std::size_t base);

  replay_header header_;
  bool has_header_ = false;
  std::vector<std::int64_t> q_;     // quantized positions of frame_
  std::vector<std::int64_t> next_;  // a record's positions until it has fully decoded
  int frame_ = 0;
  std::optional<replay_result> result_;
};

// Random access into a replay file: open() checks the magic, version,
// checksum, header, trailer and index; positions() decodes one frame from the
// nearest keyframe at or before it. The bytes must outlive the reader.
class replay_reader {
 public:
  static replay_expected<replay_reader> open(std::span<const std::uint8_t> file);

  const replay_header& header() const { return start_.header(); }
  const replay_result& result() const { return result_; }
  const std::vector<keyframe_entry>& index() const { return index_; }
  std::size_t trailer_offset() const { return trailer_offset_; }
  std::size_t records_offset() const { return records_offset_; }

  // Frame `f` in 0..frames.
  replay_expected<frame_positions> positions(int f) const;

 private:
  replay_reader() = default;

  std::span<const std::uint8_t> file_;
  replay_stream_decoder start_;  // holds the header, at frame 0
  replay_result result_;
  std::vector<keyframe_entry> index_;
  std::size_t records_offset_ = 0, trailer_offset_ = 0;
};

// Decodes and checks a whole file, every record and the index included.
replay_expected<replay> decode_replay(std::span<const std::uint8_t> file);

}  // namespace soda
