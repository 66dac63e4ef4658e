#include "bouts/model_cache.hpp"

#include <stdexcept>

#include "soda/bout.hpp"
#include "soda/model_xml.hpp"
#include "soda/utf8.hpp"
#include "storage/models.hpp"

namespace soda::server::bouts {

std::shared_ptr<const cached_model> model_cache::get(storage::row_id id) {
  {
    std::scoped_lock lock(mutex_);
    if (auto it = entries_.find(id); it != entries_.end()) return it->second;
  }
  const auto [record, xml] = db_.read([id](storage::sql::transaction& t) {
    return std::pair(storage::models::find(t, id), storage::models::xml(t, id));
  });
  if (!record || !xml) throw std::runtime_error("model " + std::to_string(id) + " does not exist");
  // The loader refuses text that is not UTF-8, which an upload from before it
  // did may hold (in a comment, say). Its numbers are ASCII either way, so a
  // repaired copy plays the same bout; the database keeps the upload as it was.
  auto loaded = load_model(valid_utf8(*xml) ? *xml : repair_utf8(*xml));
  if (!loaded) {
    throw std::runtime_error("model " + std::to_string(id) + " no longer loads: " +
                             loaded.error().to_string());
  }
  auto entry = std::make_shared<cached_model>();
  entry->model = std::move(*loaded);
  entry->model.name = record->name;  // the ladder's name, not the file's (often just "model")
  if (record->natural_direction) {
    entry->natural_direction = *record->natural_direction;
  } else {
    entry->natural_direction = natural_direction(entry->model);
    db_.write(storage::models::set_natural_direction, id, entry->natural_direction);
    events_.publish(events::model_changed{id, events::model_change::natural_direction});
  }
  std::scoped_lock lock(mutex_);
  return entries_.try_emplace(id, std::move(entry)).first->second;
}

}  // namespace soda::server::bouts
