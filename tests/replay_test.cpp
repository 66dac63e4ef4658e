// The replay format against the engine: bouts recorded with replay_recorder
// decode to within 1/512 px of every position the engine produced; seeking,
// streaming and whole-file decoding agree exactly; damaged files are refused
// with the right error. The tiny models are built here, so those tests never
// need ../shared; the real-model tests skip without it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <pugixml.hpp>
#include <xxhash.h>

#include "replay_svg.hpp"
#include "soda/replay.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

using bytes_t = std::vector<std::uint8_t>;

// A four-mass walker: a box with one muscle across it.
model tiny_model(const std::string& name) {
  model m;
  m.name = name;
  m.friction = 0.03;
  m.gravity = 0.4;
  m.springyness = 0.2;
  m.wave_ = {0.6, 0.0, 0.02, "forward"};
  m.masses = {{1, 0, 0, 0, 0}, {2, 40, 0, 0, 0}, {3, 0, 30, 0, 0}, {4, 40, 30, 0, 0}};
  m.springs = {{1, 0, 1, 40}, {2, 2, 3, 40}, {3, 0, 2, 30}, {4, 1, 3, 30}, {5, 0, 3, 50}};
  m.muscles = {{6, 1, 2, 50, 0.3, 0.25}};
  return m;
}

// The engine's own positions, frame 0 included, next to the recording.
class capturing_recorder : public replay_recorder {
 public:
  void begin(const bout_setup& s) override {
    replay_recorder::begin(s);
    add(s.left_start, s.right_start);
  }
  void frame(const frame_view& v) override {
    replay_recorder::frame(v);
    add(v.left, v.right);
  }
  std::vector<std::vector<double>> frames;  // record order: left x, left y, right x, right y

 private:
  void add(const body_view& l, const body_view& r) {
    std::vector<double> all;
    for (const auto* s : {&l.x, &l.y, &r.x, &r.y}) all.insert(all.end(), s->begin(), s->end());
    frames.push_back(std::move(all));
  }
};

struct recorded {
  bout_result result;
  std::vector<std::vector<double>> engine;
  bytes_t file;
};

recorded record(const model& l, const model& r, const bout_settings& s = {}) {
  capturing_recorder rec;
  recorded out;
  out.result = run_bout(l, r, s, &rec);
  EXPECT_TRUE(rec.complete());
  out.engine = std::move(rec.frames);
  out.file = rec.bytes();
  return out;
}

const recorded& tiny_bout() {
  static const recorded r = [] {
    bout_settings s;
    s.seconds = 6;
    return record(tiny_model("tiny & <left>"), tiny_model("tiny right"), s);
  }();
  return r;
}

std::vector<double> flat(const frame_view& v) {
  std::vector<double> all;
  for (const auto* s : {&v.left.x, &v.left.y, &v.right.x, &v.right.y}) all.insert(all.end(), s->begin(), s->end());
  return all;
}

// Cuts a file into its messages: the header, then every record up to the trailer.
std::vector<std::span<const std::uint8_t>> messages(const bytes_t& file) {
  std::vector<std::span<const std::uint8_t>> out;
  const std::span<const std::uint8_t> all(file);
  const auto header = replay_header_size(all);
  EXPECT_TRUE(header.has_value());
  out.push_back(all.first(*header));
  std::size_t pos = *header;
  while (true) {
    const auto size = replay_record_size(all.subspan(pos));
    EXPECT_TRUE(size.has_value());
    out.push_back(all.subspan(pos, *size));
    if (file[pos] == static_cast<std::uint8_t>(record_kind::trailer)) break;
    pos += *size;
  }
  return out;
}

void reseal(bytes_t& file) {
  const std::uint64_t h = XXH64(file.data(), file.size() - 12, 0);
  for (int i = 0; i < 8; ++i) file[file.size() - 12 + i] = static_cast<std::uint8_t>(h >> (8 * i));
}

replay_errc error_of(const bytes_t& file) {
  const auto r = decode_replay(file);
  EXPECT_FALSE(r.has_value());
  return r ? replay_errc::malformed : r.error().code;
}

// Every check that a recording must pass against the bout that made it.
void check_round_trip(const model& l, const model& r, const recorded& rec) {
  const auto decoded = decode_replay(rec.file);
  ASSERT_TRUE(decoded) << decoded.error().to_string();
  const replay& d = *decoded;
  EXPECT_EQ(d.header.left.name, l.name);
  EXPECT_EQ(d.header.right.name, r.name);
  EXPECT_EQ(d.header.left.masses, static_cast<int>(l.masses.size()));
  EXPECT_EQ(d.header.right.links.size(), r.springs.size() + r.muscles.size());
  EXPECT_EQ(d.header.left.inverted, rec.result.left.inverted);
  EXPECT_EQ(d.header.left.mirrored, rec.result.left.mirrored);
  EXPECT_EQ(d.header.right.flipped(), rec.result.right.flipped);
  EXPECT_EQ(d.result.tunnelled, rec.result.tunnelled);
  EXPECT_EQ(d.header.frames, rec.result.frames);
  EXPECT_EQ(d.result.frames, rec.result.frames);
  EXPECT_EQ(d.result.score, rec.result.score);
  EXPECT_EQ(d.result.result, rec.result.result);
  ASSERT_EQ(d.result.contact.has_value(), rec.result.contact.has_value());
  if (d.result.contact) {
    EXPECT_EQ(d.result.contact->frame, rec.result.contact->frame);
    EXPECT_EQ(d.result.contact->x, rec.result.contact->x);
  }
  EXPECT_EQ(d.result.trajectory_hash, rec.result.trajectory_hash);
  EXPECT_EQ(d.result.saturated, 0u);
  EXPECT_EQ(d.index.size(), static_cast<std::size_t>(d.header.frames / default_keyframe_interval));

  ASSERT_EQ(rec.engine.size(), static_cast<std::size_t>(d.header.frames + 1));
  double worst = 0;
  for (int f = 0; f <= d.header.frames; ++f) {
    const std::vector<double> got = flat(d.at(f));
    const std::vector<double>& want = rec.engine[static_cast<std::size_t>(f)];
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::abs(got[i] - want[i]));
  }
  EXPECT_LE(worst, replay_max_error);
}

TEST(ReplayTiny, DecodesWithinHalfAUnitOfTheEngine) {
  const recorded& rec = tiny_bout();
  check_round_trip(tiny_model("tiny & <left>"), tiny_model("tiny right"), rec);
}

TEST(ReplayTiny, SameBoutSameBytes) {
  bout_settings s;
  s.seconds = 6;
  EXPECT_EQ(record(tiny_model("tiny & <left>"), tiny_model("tiny right"), s).file, tiny_bout().file);
}

TEST(ReplayTiny, SeekingEqualsSequentialDecoding) {
  const bytes_t& file = tiny_bout().file;
  const auto d = decode_replay(file);
  ASSERT_TRUE(d);
  const auto reader = replay_reader::open(file);
  ASSERT_TRUE(reader) << reader.error().to_string();
  EXPECT_EQ(reader->header(), d->header);
  EXPECT_EQ(reader->result(), d->result);
  EXPECT_EQ(reader->index(), d->index);
  for (int f = 0; f <= d->header.frames; ++f) {
    const auto p = reader->positions(f);
    ASSERT_TRUE(p) << p.error().to_string();
    ASSERT_EQ(p->frame, f);
    ASSERT_EQ(flat(p->view()), flat(d->at(f))) << "frame " << f;
  }
  EXPECT_FALSE(reader->positions(d->header.frames + 1));
  EXPECT_FALSE(reader->positions(-1));
}

// A late joiner gets the header and then starts at a keyframe.
TEST(ReplayTiny, LateJoinerStartsAtAnyKeyframe) {
  const bytes_t& file = tiny_bout().file;
  const auto d = decode_replay(file);
  ASSERT_TRUE(d);
  const auto msgs = messages(file);
  for (const keyframe_entry& k : d->index) {
    replay_stream_decoder s;
    ASSERT_TRUE(s.accept_header(msgs[0]));
    std::size_t m = 1;
    while (msgs[m].data() != file.data() + k.offset) ++m;
    // Only this keyframe and the deltas after it are read.
    for (int f = k.frame; f < std::min(k.frame + d->header.keyframe_interval, d->header.frames + 1); ++f, ++m) {
      const auto kind = s.accept_record(msgs[m]);
      ASSERT_TRUE(kind) << kind.error().to_string();
      ASSERT_EQ(*kind, f == k.frame ? record_kind::keyframe : record_kind::delta);
      ASSERT_EQ(s.frame(), f);
      ASSERT_EQ(flat(s.positions().view()), flat(d->at(f))) << "frame " << f;
    }
  }
  // A delta cannot start a stream after frame 0.
  replay_stream_decoder s;
  ASSERT_TRUE(s.accept_header(msgs[0]));
  const auto late_delta = s.accept_record(msgs[2]);
  ASSERT_FALSE(late_delta);
  EXPECT_EQ(late_delta.error().code, replay_errc::malformed);
  EXPECT_EQ(s.frame(), 0);
}

void check_stream_equals_file(const bytes_t& file) {
  const auto d = decode_replay(file);
  ASSERT_TRUE(d);
  replay_stream_decoder s;
  const auto msgs = messages(file);
  ASSERT_TRUE(s.accept_header(msgs[0]));
  EXPECT_EQ(s.header(), d->header);
  ASSERT_EQ(flat(s.positions().view()), flat(d->at(0)));
  for (std::size_t m = 1; m < msgs.size(); ++m) {
    const auto kind = s.accept_record(msgs[m]);
    ASSERT_TRUE(kind) << kind.error().to_string();
    if (*kind == record_kind::trailer) break;
    ASSERT_EQ(flat(s.positions().view()), flat(d->at(s.frame()))) << "frame " << s.frame();
  }
  EXPECT_EQ(s.frame(), d->header.frames);
  ASSERT_TRUE(s.result());
  EXPECT_EQ(*s.result(), d->result);
}

TEST(ReplayTiny, StreamingDecoderEqualsWholeFileDecoder) { check_stream_equals_file(tiny_bout().file); }

TEST(ReplayTiny, CorruptedByteIsAChecksumError) {
  const bytes_t& good = tiny_bout().file;
  // Header body, a delta, a keyframe, the trailer and the index, one byte each.
  const auto d = decode_replay(good);
  ASSERT_TRUE(d);
  for (const std::size_t at : {std::size_t{12}, good.size() / 3, d->index[2].offset + 3, good.size() - 30,
                               good.size() - 18}) {
    bytes_t bad = good;
    bad[at] ^= 0x10;
    const auto r = decode_replay(bad);
    ASSERT_FALSE(r) << "byte " << at;
    EXPECT_EQ(r.error().code, replay_errc::checksum_mismatch) << r.error().to_string();
    EXPECT_NE(r.error().message.find("checksum"), std::string::npos);
    EXPECT_FALSE(replay_reader::open(bad));
  }
}

TEST(ReplayTiny, TruncatedFileIsRefused) {
  const bytes_t& good = tiny_bout().file;
  for (std::size_t n = 0; n < good.size(); ++n) {
    const bytes_t cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    const auto r = decode_replay(cut);
    ASSERT_FALSE(r) << n << " bytes";
    EXPECT_EQ(r.error().code, replay_errc::truncated) << n << " bytes: " << r.error().to_string();
  }
  // A record cut short on the wire.
  const auto msgs = messages(good);
  replay_stream_decoder s;
  ASSERT_TRUE(s.accept_header(msgs[0]));
  const auto r = s.accept_record(msgs[1].first(msgs[1].size() - 1));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, replay_errc::truncated);
  EXPECT_FALSE(replay_stream_decoder{}.accept_header(msgs[0].first(msgs[0].size() - 1)));
}

TEST(ReplayTiny, WrongMagicAndUnknownVersionAreRefused) {
  bytes_t bad = tiny_bout().file;
  bad[0] = 'X';
  EXPECT_EQ(error_of(bad), replay_errc::bad_magic);
  EXPECT_NE(decode_replay(bad).error().message.find("SSRP"), std::string::npos);
  EXPECT_EQ(error_of(bytes_t{'<', '?', 'x'}), replay_errc::bad_magic);

  bad = tiny_bout().file;
  bad[4] = 2;
  EXPECT_EQ(error_of(bad), replay_errc::unsupported_version);
  EXPECT_NE(decode_replay(bad).error().message.find("version 2"), std::string::npos);
}

TEST(ReplayTiny, OutOfRangeValuesAreRefusedEvenWithAGoodChecksum) {
  const bytes_t& good = tiny_bout().file;
  const auto reader = replay_reader::open(good);
  ASSERT_TRUE(reader);
  // The trailer: kind, length, frames (2-byte varint), score, winner.
  const std::size_t trailer = reader->trailer_offset();
  ASSERT_EQ(good[trailer], static_cast<std::uint8_t>(record_kind::trailer));
  bytes_t bad = good;
  const std::size_t winner_at = trailer + 2 + 2 + 1;
  ASSERT_LE(bad[winner_at], 2);
  bad[winner_at] = 7;
  reseal(bad);
  const auto r = decode_replay(bad);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, replay_errc::out_of_range) << r.error().to_string();
  EXPECT_EQ(r.error().offset, winner_at);
  EXPECT_NE(r.error().message.find("winner"), std::string::npos);
}

TEST(ReplayTiny, StreamDecoderChecksRangesAndSkipsOptionalRecords) {
  const auto msgs = messages(tiny_bout().file);
  replay_stream_decoder s;
  EXPECT_FALSE(s.accept_record(msgs[1])) << "a record before the header";
  ASSERT_TRUE(s.accept_header(msgs[0]));
  EXPECT_FALSE(s.accept_header(msgs[0])) << "a second header";

  const bytes_t optional_record = {0x90, 0x02, 0xaa, 0xbb};
  const auto k = s.accept_record(optional_record);
  ASSERT_TRUE(k) << k.error().to_string();
  EXPECT_EQ(static_cast<int>(*k), 0x90);
  EXPECT_EQ(s.frame(), 0);

  const bytes_t unknown_kind = {0x05, 0x00};
  ASSERT_FALSE(s.accept_record(unknown_kind));
  EXPECT_EQ(s.accept_record(unknown_kind).error().code, replay_errc::malformed);

  // A keyframe for frame 1 whose first position is 2^49 units.
  bytes_t huge = {0x01, 0x00, 0x01};
  std::uint64_t z = std::uint64_t{1} << 50;  // zigzag(2^49)
  while (z >= 0x80) huge.push_back(static_cast<std::uint8_t>(z | 0x80)), z >>= 7;
  huge.push_back(static_cast<std::uint8_t>(z));
  huge.resize(huge.size() + s.header().stride() - 1, 0);
  huge[1] = static_cast<std::uint8_t>(huge.size() - 2);
  ASSERT_LT(huge.size() - 2, 0x80u);
  const auto r = s.accept_record(huge);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, replay_errc::out_of_range) << r.error().to_string();
  EXPECT_EQ(r.error().offset, 3u);
  EXPECT_EQ(s.frame(), 0);

  ASSERT_TRUE(s.accept_record(msgs[1])) << "the decoder is unharmed by refused records";
  EXPECT_EQ(s.frame(), 1);
}

// A hand-made setup: the model on both sides, every mass at `xs`.
bout_setup setup_for(const model& m, int frames, const std::vector<double>& xs) {
  bout_setup s;
  s.left = s.right = &m;
  s.frames = frames;
  s.left_start = s.right_start = {xs, xs};
  return s;
}

TEST(ReplayTiny, EncoderRefusesFramesOutOfOrder) {
  const model m = tiny_model("a");
  const std::vector<double> xs(m.masses.size(), 1.0);
  const bout_setup setup = setup_for(m, 10, xs);
  replay_encoder e(setup);
  bytes_t out;
  EXPECT_THROW(e.append_frame({2, {xs, xs}, {xs, xs}}, out), std::invalid_argument);
  EXPECT_EQ(e.append_frame({1, {xs, xs}, {xs, xs}}, out), record_kind::delta);
  const std::vector<double> short_xs(2, 1.0);
  EXPECT_THROW(e.append_frame({2, {short_xs, short_xs}, {xs, xs}}, out), std::invalid_argument);
  EXPECT_THROW(replay_encoder(setup, 0), std::invalid_argument);
}

TEST(ReplayTiny, ImpossiblePositionsAreSaturatedAndCounted) {
  const model m = tiny_model("a");
  const std::vector<double> xs(m.masses.size(), 1.0);
  std::vector<double> wild = xs;
  wild[0] = 1e300;
  wild[1] = std::nan("");
  const bout_setup setup = setup_for(m, 1, xs);
  replay_recorder rec;
  rec.begin(setup);
  rec.frame({1, {wild, xs}, {xs, xs}});
  bout_result res;
  res.frames = 1;
  rec.end(res);
  const auto d = decode_replay(rec.bytes());
  ASSERT_TRUE(d) << d.error().to_string();
  EXPECT_EQ(d->result.saturated, 2u);
  EXPECT_EQ(d->at(1).left.x[0], std::ldexp(static_cast<double>(replay_max_abs_quantized), -8));
  EXPECT_EQ(d->at(1).left.x[1], 0.0);
}

// The worked example of docs/replay-format.md, section 10, byte for byte.
TEST(ReplayTiny, SpecExampleBytes) {
  model l, r;
  l.name = "L";
  l.masses = {{1, 0, 0, 0, 0}, {2, 10, 0, 0, 0}};
  l.springs = {{3, 0, 1, 10}};
  r.name = "R";
  r.masses = {{1, 0, 0, 0, 0}};
  bout_setup s;
  s.left = &l;
  s.right = &r;
  s.frames = 3;
  s.settings.seconds = 0;
  s.settings.right = direction::as_saved;
  s.centre_x = 425;
  s.left_side.name = "L";
  s.left_side.flipped = s.left_side.inverted = true;
  s.right_side.name = "R";
  const std::vector<std::vector<double>> lx = {{415, 425}, {415.5, 425}, {416, 425.001}, {416.5, 425}};
  const std::vector<std::vector<double>> ly = {{0, 0}, {0.25, 0}, {0.5, 0}, {0.25, 0}};
  const std::vector<std::vector<double>> rx = {{435}, {434.75}, {434.5}, {-3}};
  const std::vector<std::vector<double>> ry = {{0}, {0}, {1.0 / 1024}, {0}};
  s.left_start = {lx[0], ly[0]};
  s.right_start = {rx[0], ry[0]};
  replay_recorder rec(2);
  rec.begin(s);
  for (std::size_t f = 1; f <= 3; ++f)
    rec.frame({static_cast<int>(f), {lx[f], ly[f]}, {rx[f], ry[f]}});
  bout_result res;
  res.frames = 3;
  res.score = 1;
  res.result = winner::left;
  res.contact = first_contact{2, 425.5};
  res.trajectory_hash = 0x0123456789abcdefull;
  rec.end(res);

  // Grouped as in the spec's listing: prefix, header body, records, footer.
  const std::string want = std::string("53535250" "0100" "37000000") +
                           "07636c6173736963" "00" "03" "0000000000908a40" "0000000000907a40" "02" "08" +
                           "014c" "02" "01" "02" "01" "000100" + "0152" "00" "00" "01" "00" +
                           "80fc0c" "80a40d" "00" "00" "80cc0d" "00" +
                           "0209" "01" "8002008001007f00" +
                           "010e" "02" "80800d80a40d8002" "0080ca0d00" +
                           "020a" "03" "8002007f00ffd50d00" +
                           "0317" "03" "02" "00" "01" "02" "0000000000987a40" "efcdab8967452301" "00" "00" +
                           "0404" "68" "01" "024c" +
                           "81000000" "8bb889b38428daa8" "53535245";
  std::string got;
  for (const std::uint8_t b : rec.bytes()) {
    char h[3];
    std::snprintf(h, sizeof h, "%02x", b);
    got += h;
  }
  EXPECT_EQ(got, want);
  const auto d = decode_replay(rec.bytes());
  ASSERT_TRUE(d) << d.error().to_string();
  EXPECT_EQ(flat(d->at(2)), (std::vector<double>{416, 425, 0.5, 0, 434.5, 0}));
  EXPECT_EQ(flat(d->at(3)), (std::vector<double>{416.5, 425, 0.25, 0, -3, 0}));
}

// ---- Real models ------------------------------------------------------------

struct pair_case {
  const char* left;
  const char* right;
};

class ReplayReal : public ::testing::TestWithParam<pair_case> {};

TEST_P(ReplayReal, RoundTripsSixtySecondBouts) {
  SODA_REQUIRE_SHARED_MODELS();
  const model l = test::shared_model(GetParam().left);
  const model r = test::shared_model(GetParam().right);
  const recorded rec = record(l, r);
  check_round_trip(l, r, rec);
  check_stream_equals_file(rec.file);

  const auto d = decode_replay(rec.file);
  ASSERT_TRUE(d);
  const auto reader = replay_reader::open(rec.file);
  ASSERT_TRUE(reader);
  // Either side of every keyframe, and the last frame.
  for (const keyframe_entry& k : d->index)
    for (const int f : {k.frame - 1, k.frame, k.frame + 1, d->header.frames}) {
      const auto p = reader->positions(f);
      ASSERT_TRUE(p) << p.error().to_string();
      ASSERT_EQ(flat(p->view()), flat(d->at(f))) << "frame " << f;
    }

  const std::size_t raw = static_cast<std::size_t>(d->header.frames + 1) * d->header.stride() * sizeof(double);
  std::cout << "  " << l.name << " vs " << r.name << ": " << rec.file.size() << " bytes, raw doubles "
            << raw << " bytes (" << static_cast<double>(raw) / static_cast<double>(rec.file.size())
            << "x), " << static_cast<double>(rec.file.size()) / static_cast<double>(d->header.frames)
            << " bytes/frame for " << d->header.stride() << " values; score " << d->result.score
            << ", trajectory hash " << std::hex << d->result.trajectory_hash << std::dec << "\n";
}

INSTANTIATE_TEST_SUITE_P(Replay, ReplayReal,
                         ::testing::Values(pair_case{"daintywalker", "carefulslug"},
                                           pair_case{"climber", "monster_truck"},
                                           pair_case{"car", "treader"}),
                         [](const auto& p) {
                           return std::string(p.param.left) + "_" + p.param.right;
                         });

// ---- SVG --------------------------------------------------------------------

void check_svg(const replay& r) {
  const std::string svg = cli::render_replay_svg(r);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(svg.c_str());
  ASSERT_TRUE(parsed) << parsed.description() << " at " << parsed.offset;
  const pugi::xml_node root = doc.child("svg");
  ASSERT_TRUE(root);
  EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.w3.org/2000/svg");
  EXPECT_TRUE(root.attribute("viewBox"));
  std::string text;
  for (const pugi::xpath_node& t : doc.select_nodes("//text")) text += t.node().child_value(), text += '\n';
  for (const pugi::xpath_node& t : doc.select_nodes("//tspan")) text += t.node().child_value(), text += '\n';
  EXPECT_NE(text.find(r.header.left.name), std::string::npos) << text;
  EXPECT_NE(text.find(r.header.right.name), std::string::npos) << text;
  const std::size_t links = r.header.left.links.size() + r.header.right.links.size();
  // Two frames of links, the ground and the contact line.
  EXPECT_EQ(doc.select_nodes("//line").size(), 2 * links + 1 + (r.result.contact ? 1 : 0));
  EXPECT_EQ(doc.select_nodes("//circle").size(), r.header.stride());
  EXPECT_EQ(static_cast<bool>(doc.select_node("//*[@id='first-contact']")), r.result.contact.has_value());
}

TEST(ReplaySvg, ParsesAsXmlAndNamesBothModels) {
  const auto d = decode_replay(tiny_bout().file);
  ASSERT_TRUE(d);
  check_svg(*d);
}

TEST(ReplaySvg, RealBout) {
  SODA_REQUIRE_SHARED_MODELS();
  const auto d = decode_replay(record(test::shared_model("climber"), test::shared_model("monster_truck")).file);
  ASSERT_TRUE(d);
  ASSERT_TRUE(d->result.contact);
  check_svg(*d);
}

}  // namespace
}  // namespace soda
