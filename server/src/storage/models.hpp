// The models table and its families (migrations 0001, 0006). Reads and writes
// only, each on the caller's transaction. A model is never changed after
// upload except for its ladder state (write_fit), its cached natural
// direction and `retired`; the upload quota is checked in the same
// transaction as the insert, so concurrent uploads cannot pass it together.
#pragma once

#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "storage/records.hpp"
#include "storage/sql/connection.hpp"
#include "utc_time.hpp"

namespace soda::server::storage {

struct upload_quota {
  int models = 20;                                     // per account ...
  std::chrono::seconds window{std::chrono::hours(1)};  // ... per this long
};
struct duplicate_model {
  row_id existing_id = 0;
};
struct over_quota {
  std::chrono::seconds retry_after{0};
};
using upload_refusal = std::variant<duplicate_model, over_quota>;

// What a model with no facts shows: the fit's prior.
struct rating_prior {
  double rating = 1500, uncertainty = 400;
};

}  // namespace soda::server::storage

namespace soda::server::storage::models {

// `quota` is skipped when empty (the admin, the server's own seeding).
std::variant<model_record, upload_refusal> insert(sql::transaction& t, const new_model& m,
                                                  std::optional<upload_quota> quota,
                                                  rating_prior prior, utc_ms now);
std::optional<model_record> find(sql::transaction& t, row_id id);
std::optional<std::string> xml(sql::transaction& t, row_id id);
std::optional<row_id> by_hash(sql::transaction& t, const std::string& hash);
std::vector<model_record> list(sql::transaction& t, int offset, int limit, std::optional<row_id> owner);
int count(sql::transaction& t, std::optional<row_id> owner);
// Both exist and neither is retired.
bool both_active(sql::transaction& t, row_id a, row_id b);
// Sets `retired` once; false when it was set already or there is no model.
bool set_retired(sql::transaction& t, row_id id, const std::string& now);
void set_natural_direction(sql::transaction& t, row_id id, int direction);
// The parent (if any) and at most `max_children` children, newest first.
model_family family_of(sql::transaction& t, row_id model_id, int max_children);
// Active models, best first: rating, then lower deviation, then lower id.
// `provisional` is left false: the ladder decides it.
std::vector<ladder_row> ladder(sql::transaction& t);
// Active models by id, as the ladder service's state holds them.
std::vector<ladder_model> active(sql::transaction& t);
// A refit's ratings and counters.
void write_fit(sql::transaction& t, std::span<const model_fit> models);

}  // namespace soda::server::storage::models
