// Parsed models by id, for the workers. A model never changes after upload,
// so an entry, once built, is valid for the life of the process. Building one
// parses the stored XML and, the first time a model ever plays, runs the
// solo bout that finds its natural direction (stored, so that happens once
// per model, not per process; then model_changed/natural_direction is
// published). CPU-bound: call from worker threads only.
// Thread-safe; two workers asking for the same new model may both build it.
#pragma once

#include <memory>
#include <mutex>
#include <unordered_map>

#include "events/bus.hpp"
#include "soda/model.hpp"
#include "storage/database.hpp"
#include "storage/records.hpp"

namespace soda::server::bouts {

struct cached_model {
  soda::model model;
  int natural_direction = 1;
};

class model_cache {
 public:
  model_cache(storage::database& db, events::bus& events) : db_(db), events_(events) {}
  // Throws std::runtime_error if the model is missing or its XML no longer loads.
  std::shared_ptr<const cached_model> get(storage::row_id id);

 private:
  storage::database& db_;
  events::bus& events_;
  std::mutex mutex_;
  std::unordered_map<storage::row_id, std::shared_ptr<const cached_model>> entries_;
};

}  // namespace soda::server::bouts
