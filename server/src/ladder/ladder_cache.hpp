// The ladder as GET /api/ladder serves it: one snapshot of the store's ranking,
// with each page serialised once and then shared by every request for it. A
// refit, a booking, an upload or a retirement (events ladder_changed and
// model_changed, wired in app.cpp) invalidates the snapshot; the next
// reader rebuilds it (one reader at a time, the others wait for it rather than
// all querying SQLite). Thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::ladder {

class ladder_cache {
 public:
  // A model is provisional until it has `placement_matches` facts; `progress`
  // is what each snapshot shows as "progress" (the ladder service's).
  ladder_cache(storage::database& db, int placement_matches,
               std::function<nlohmann::json()> progress)
      : db_(db), placement_matches_(placement_matches), progress_(std::move(progress)) {}

  // Cheap and non-blocking (one short lock): safe on any thread.
  void invalidate();
  // The JSON body of one page.
  std::shared_ptr<const std::string> page(int offset, int limit);
  // A page of the rows whose model name or owner name holds `text`, ignoring
  // ASCII case; `total` counts those rows and each keeps its ladder rank.
  // Not kept: every query is a filter over the snapshot's rows.
  std::shared_ptr<const std::string> search(std::string_view text, int offset, int limit);
  // 1-based rank of an active model.
  std::optional<int> rank_of(storage::row_id model);
  std::uint64_t generation() const;

 private:
  struct snapshot {
    std::uint64_t generation = 0;
    std::vector<storage::ladder_row> rows;
    std::unordered_map<storage::row_id, int> ranks;
    nlohmann::json progress;
    std::mutex pages_mutex;
    std::map<std::pair<int, int>, std::shared_ptr<const std::string>> pages;
  };
  // One page of GET /api/ladder, as the client reads it, serialised once.
  static std::shared_ptr<const std::string> page_text(const snapshot& s, nlohmann::json entries,
                                                      int total, int offset, int limit);
  std::shared_ptr<snapshot> current();
  static constexpr std::size_t max_cached_pages = 256;

  storage::database& db_;
  int placement_matches_;
  std::function<nlohmann::json()> progress_;
  mutable std::mutex mutex_;      // guards snapshot_ and generation_
  std::mutex rebuild_mutex_;      // one rebuild at a time
  std::shared_ptr<snapshot> snapshot_;
  std::uint64_t generation_ = 1;
};

}  // namespace soda::server::ladder
