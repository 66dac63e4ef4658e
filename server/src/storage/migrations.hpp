// The SQL files of migrations/, compiled into the server (see server/CMakeLists.txt),
// so a server binary always carries the schema it was built for.
// Ordered by version; version N is the file migrations/NNNN_*.sql.
#pragma once

#include <span>
#include <string_view>

namespace soda::server::storage {

struct migration {
  int version = 0;
  std::string_view name;  // the file name
  std::string_view sql;
};

std::span<const migration> embedded_migrations();

}  // namespace soda::server::storage
