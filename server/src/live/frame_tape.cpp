#include "live/frame_tape.hpp"

namespace soda::server::live {

namespace {

shared_bytes share(std::span<const std::uint8_t> b) {
  return std::make_shared<const std::string>(reinterpret_cast<const char*>(b.data()), b.size());
}

}  // namespace

int frame_tape::keyframe_at_or_before(int f) const {
  for (int k = f; k >= 1; --k) {
    if (records_[static_cast<std::size_t>(k - 1)].keyframe) return k;
    if (f - k > keyframe_interval_) break;  // keyframes are every interval frames
  }
  return 0;
}

tl::expected<frame_tape, std::string> frame_tape::from_replay_file(
    std::span<const std::uint8_t> file) {
  auto reader = replay_reader::open(file);
  if (!reader) return tl::unexpected(reader.error().to_string());
  frame_tape t;
  t.keyframe_interval_ = reader->header().keyframe_interval;
  const auto header_size = replay_header_size(file);
  if (!header_size) return tl::unexpected(header_size.error().to_string());
  t.header_ = share(file.first(*header_size));
  replay_stream_decoder decoder;
  if (auto ok = decoder.accept_header(file.first(*header_size)); !ok)
    return tl::unexpected(ok.error().to_string());
  std::size_t at = *header_size;
  while (at < reader->trailer_offset()) {
    const auto rest = file.subspan(at);
    const auto size = replay_record_size(rest);
    if (!size) return tl::unexpected(size.error().to_string());
    const auto record = rest.first(*size);
    const auto kind = decoder.accept_record(record);
    if (!kind) return tl::unexpected(kind.error().to_string());
    if (*kind == record_kind::keyframe || *kind == record_kind::delta) {
      t.records_.push_back({share(record), *kind == record_kind::keyframe});
      t.bytes_ += record.size();
    }
    at += *size;
  }
  const auto trailer_size = replay_record_size(file.subspan(at));
  if (!trailer_size) return tl::unexpected(trailer_size.error().to_string());
  t.trailer_ = share(file.subspan(at, *trailer_size));
  std::vector<std::uint8_t> key;
  append_keyframe_record(decoder.frame(), decoder.quantized(), key);
  t.final_keyframe_ = share(key);
  t.bytes_ += t.header_->size() + t.trailer_->size() + key.size();
  return t;
}

void tape_recorder::begin(const bout_setup& setup) {
  encoder_.emplace(setup);
  tape_ = frame_tape{};
  tape_.keyframe_interval_ = encoder_->header().keyframe_interval;
  tape_.records_.reserve(static_cast<std::size_t>(setup.frames));
  scratch_.clear();
  encoder_->append_header(scratch_);
  tape_.header_ = share(scratch_);
  tape_.bytes_ = scratch_.size();
}

void tape_recorder::frame(const frame_view& v) {
  scratch_.clear();
  const record_kind kind = encoder_->append_frame(v, scratch_);
  tape_.records_.push_back({share(scratch_), kind == record_kind::keyframe});
  tape_.bytes_ += scratch_.size();
}

void tape_recorder::end(const bout_result& r) {
  scratch_.clear();
  encoder_->append_trailer(r, scratch_);
  tape_.trailer_ = share(scratch_);
  scratch_.clear();
  append_keyframe_record(tape_.frames(), encoder_->last_quantized(), scratch_);
  tape_.final_keyframe_ = share(scratch_);
  tape_.bytes_ += tape_.trailer_->size() + scratch_.size();
}

}  // namespace soda::server::live
