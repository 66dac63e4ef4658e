// Opening the SQLite file: WAL, foreign keys, a busy timeout, and the schema
// brought up to date. Each migration runs in its own transaction together with
// the `PRAGMA user_version` that records it, so a crash leaves the file at a
// whole version. A file from a newer server is refused rather than guessed at.
#pragma once

#include <span>
#include <string>

#include <SQLiteCpp/Database.h>

#include "storage/migrations.hpp"

namespace soda::server::storage {

// Opens (creating if needed) and migrates. Throws std::runtime_error with a
// plain sentence when the file cannot be opened or is newer than this server.
SQLite::Database open_database(const std::string& path,
                               std::span<const migration> migrations = embedded_migrations());

int schema_version(SQLite::Database& db);

}  // namespace soda::server::storage
