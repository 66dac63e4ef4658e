// Writing a bout row: the one binding of a bout_spec's columns, shared by every
// statement that inserts bouts (store.cpp, store_budgets.cpp). Parameters ?1-?10
// are kind, priority, left_id, right_id, ruleset, seconds, left_dir, right_dir,
// requested_by and live, in that order.
#pragma once

#include <SQLiteCpp/Statement.h>

#include "storage/records.hpp"

namespace soda::server::storage {

void bind_bout_spec(SQLite::Statement& q, const bout_spec& s, int priority);

}  // namespace soda::server::storage
