-- Names stored before the server checked UTF-8 at its edges (a Latin-1 model
-- name, say) are repaired in place: each ill-formed sequence becomes U+FFFD,
-- cut back to the 64-byte limit at a character boundary. Uses the functions of
-- server/src/storage/sql_functions.cpp. Account names are unique, so a
-- repaired one also takes its id ('~' is never in a name the API accepts).
-- Failed bouts' error texts are left alone: a finished bout never changes
-- (bouts_finished_once), and replies serialise them with U+FFFD anyway.
UPDATE models SET name = soda_utf8_repair(name, 64) WHERE NOT soda_utf8_valid(name);
UPDATE leagues SET name = soda_utf8_repair(name, 64) WHERE NOT soda_utf8_valid(name);
UPDATE leagues SET reason = soda_utf8_repair(reason) WHERE NOT soda_utf8_valid(reason);
UPDATE accounts SET name = soda_utf8_repair(name, 32) || '~' || id WHERE NOT soda_utf8_valid(name);
