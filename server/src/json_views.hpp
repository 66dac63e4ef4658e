// The JSON shapes of the API (docs/openapi.yaml): one function per resource,
// so every route that shows a model or a bout shows the same fields.
#pragma once

#include <optional>
#include <span>

#include <nlohmann/json.hpp>

#include "storage/records.hpp"

namespace soda::server {

nlohmann::json account_json(const storage::account& a);
nlohmann::json model_json(const storage::model_record& m, std::optional<int> rank);
// {"parent": {"id","name"} | null, "children": [{"id","name"}...]}
nlohmann::json family_json(const storage::model_family& f);
nlohmann::json bout_json(const storage::bout_record& b);
nlohmann::json match_json(const storage::match_record& m, storage::row_id perspective);
nlohmann::json ladder_entry_json(const storage::ladder_row& r, int rank);

}  // namespace soda::server
