#include "ladder/ladder_cache.hpp"

#include <algorithm>

#include "json_text.hpp"
#include "json_views.hpp"
#include "storage/models.hpp"

namespace soda::server::ladder {

void ladder_cache::invalidate() {
  std::scoped_lock lock(mutex_);
  ++generation_;
  snapshot_.reset();
}

std::uint64_t ladder_cache::generation() const {
  std::scoped_lock lock(mutex_);
  return generation_;
}

std::shared_ptr<ladder_cache::snapshot> ladder_cache::current() {
  std::uint64_t wanted;
  {
    std::scoped_lock lock(mutex_);
    if (snapshot_) return snapshot_;
    wanted = generation_;
  }
  std::scoped_lock rebuild(rebuild_mutex_);
  {
    std::scoped_lock lock(mutex_);
    if (snapshot_) return snapshot_;  // another reader rebuilt it meanwhile
    wanted = generation_;
  }
  auto s = std::make_shared<snapshot>();
  s->generation = wanted;
  // Progress first, rows second: progress says idle only once the last fit
  // is written and announced (ladder_service::idle), so rows read after it
  // are that fit's. Read the other way round, a reader during the last
  // refit could be served the rows before it beside an idle progress.
  if (progress_) s->progress = progress_();
  s->rows = db_.read(storage::models::ladder);
  for (auto& row : s->rows) row.provisional = row.matches < placement_matches_;
  for (std::size_t i = 0; i < s->rows.size(); ++i) {
    s->ranks.emplace(s->rows[i].model_id, static_cast<int>(i) + 1);
  }
  std::scoped_lock lock(mutex_);
  // An invalidation during the query means the rows may be stale: serve
  // them to this reader, but do not keep them.
  if (generation_ == wanted) snapshot_ = s;
  return s;
}

std::shared_ptr<const std::string> ladder_cache::page(int offset, int limit) {
  auto s = current();
  std::scoped_lock lock(s->pages_mutex);
  if (auto it = s->pages.find({offset, limit}); it != s->pages.end()) return it->second;
  {
    nlohmann::json entries = nlohmann::json::array();
    const auto total = static_cast<int>(s->rows.size());
    for (int i = offset; i < std::min(total, offset + limit); ++i) {
      entries.push_back(ladder_entry_json(s->rows[static_cast<std::size_t>(i)], i + 1));
    }
    auto serialized = page_text(*s, std::move(entries), total, offset, limit);
    // Odd offsets and limits are served but not all kept, so no client can
    // grow the cache without bound.
    if (s->pages.size() < max_cached_pages) s->pages.emplace(std::pair{offset, limit}, serialized);
    return serialized;
  }
}

namespace {

char fold(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool contains_folded(std::string_view haystack, std::string_view needle) {
  return std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end(),
                     [](char a, char b) { return fold(a) == fold(b); }) != haystack.end();
}

}  // namespace

std::shared_ptr<const std::string> ladder_cache::page_text(const snapshot& s, nlohmann::json entries,
                                                           int total, int offset, int limit) {
  nlohmann::json body{{"ladder", std::move(entries)},
                      {"total", total},
                      {"offset", offset},
                      {"limit", limit},
                      {"generation", s.generation},
                      {"progress", s.progress}};
  return std::make_shared<const std::string>(to_json_text(body));
}

std::shared_ptr<const std::string> ladder_cache::search(std::string_view text, int offset, int limit) {
  auto s = current();
  nlohmann::json entries = nlohmann::json::array();
  int total = 0;
  for (std::size_t i = 0; i < s->rows.size(); ++i) {
    const auto& row = s->rows[i];
    if (!contains_folded(row.name, text) && !contains_folded(row.owner_name, text)) continue;
    if (total >= offset && total < offset + limit) {
      entries.push_back(ladder_entry_json(row, static_cast<int>(i) + 1));
    }
    ++total;
  }
  return page_text(*s, std::move(entries), total, offset, limit);
}

std::optional<int> ladder_cache::rank_of(storage::row_id model) {
  auto s = current();
  if (auto it = s->ranks.find(model); it != s->ranks.end()) return it->second;
  return std::nullopt;
}

}  // namespace soda::server::ladder
