// Model families (migration 0006): a remix's parent and a model's children.
// Same rules as store.cpp: every public method takes the mutex; reads only.
#include <SQLiteCpp/Statement.h>

#include "storage/store.hpp"

namespace soda::server::storage {

model_family store::family_of(row_id model_id, int max_children) {
  std::scoped_lock lock(mutex_);
  model_family f;
  {
    SQLite::Statement q(db_,
                        "SELECT p.id, p.name FROM models m JOIN models p ON p.id = m.parent_id "
                        "WHERE m.id = ?");
    q.bind(1, model_id);
    if (q.executeStep()) f.parent = model_link{q.getColumn(0).getInt64(), q.getColumn(1).getString()};
  }
  SQLite::Statement q(db_,
                      "SELECT id, name FROM models WHERE parent_id = ? ORDER BY id DESC LIMIT ?");
  q.bind(1, model_id);
  q.bind(2, max_children);
  while (q.executeStep()) f.children.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getString()});
  return f;
}

}  // namespace soda::server::storage
