// PostgreSQL's schema: the SQL files of migrations/postgresql/, compiled in
// (server/CMakeLists.txt) beside SQLite's migrations/*.sql, and the runner
// that brings a database up to date.
//
// `schema_migrations(version, name, applied)` records what is applied. Each
// migration runs in its own transaction together with its row, so a crash
// leaves the database at a whole version. A session-level advisory lock
// (`migration_lock_key`) is held throughout, so when several nodes start at
// once one migrates and the others wait, then find nothing left to do. A
// database newer than this binary is refused rather than guessed at.
#pragma once

#include <cstdint>
#include <span>

#include "storage/migrations.hpp"
#include "storage/sql/connection.hpp"

namespace soda::server::storage::postgres {

std::span<const migration> postgres_migrations();

// The advisory lock keys of the database (one place for all of them, so two
// uses never share a key by accident): pg_advisory_lock takes a bigint.
constexpr std::int64_t migration_lock_key = 0x50da'5000'0000'0001;  // "soda" schema changes
constexpr std::int64_t season_lock_key = 0x50da'5000'0000'0002;     // league seasons (leagues::lock_seasons)
// Session locks: the node holding one runs that part for the fleet
// (node_lock.hpp). Their two-key form, (this, the schema's hash), so fleets
// in different schemas of one database each have their own.
constexpr std::int32_t matchmaker_lock_key = 0x50da'0003;
constexpr std::int32_t league_scheduler_lock_key = 0x50da'0004;

// Applies what is missing; returns the schema version after. Throws
// sql::error, or std::runtime_error when the database is newer than `migrations`.
int migrate(sql::connection& c, std::span<const migration> migrations = postgres_migrations());

// The highest applied version, 0 for an empty database.
int schema_version(sql::connection& c);

}  // namespace soda::server::storage::postgres
