-- Community leagues. A league row is one season of a double round robin;
-- a recurring league is a chain of seasons sharing `series_id` (the first
-- season's id), each pointing at the one before (`previous_id`, unique, so a
-- season is followed at most once). Fixtures are written when the season
-- starts; a fixture gets its bout when its round starts, in the same
-- transaction, and never a second one (trigger). Times as in 0001.

CREATE TABLE leagues (
  id             INTEGER PRIMARY KEY,
  owner_id       INTEGER NOT NULL REFERENCES accounts(id),
  name           TEXT NOT NULL,
  ruleset        TEXT NOT NULL,
  seconds        INTEGER NOT NULL,
  start_at       TEXT NOT NULL,               -- round 1 is due then
  round_interval INTEGER NOT NULL,            -- seconds from one round's due time to the next
  recurrence     TEXT NOT NULL CHECK (recurrence IN ('none', 'daily', 'weekly')),
  max_entries    INTEGER NOT NULL,
  series_id      INTEGER NOT NULL,
  previous_id    INTEGER UNIQUE REFERENCES leagues(id),
  season         INTEGER NOT NULL DEFAULT 1,
  status         TEXT NOT NULL DEFAULT 'open'
                 CHECK (status IN ('open', 'running', 'done', 'cancelled')),
  reason         TEXT,                        -- why a season was cancelled
  rounds         INTEGER NOT NULL DEFAULT 0,  -- set when the season starts
  current_round  INTEGER NOT NULL DEFAULT 0,  -- the last round whose bouts exist
  created        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  started        TEXT,
  finished       TEXT
) STRICT;
CREATE INDEX leagues_active ON leagues(status) WHERE status IN ('open', 'running');
CREATE INDEX leagues_by_owner ON leagues(owner_id, status);

CREATE TABLE league_entries (
  league_id INTEGER NOT NULL REFERENCES leagues(id),
  model_id  INTEGER NOT NULL REFERENCES models(id),
  entered   TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (league_id, model_id)
) STRICT;

CREATE TABLE league_fixtures (
  id        INTEGER PRIMARY KEY,
  league_id INTEGER NOT NULL REFERENCES leagues(id),
  round     INTEGER NOT NULL,
  left_id   INTEGER NOT NULL REFERENCES models(id),
  right_id  INTEGER NOT NULL REFERENCES models(id),
  bout_id   INTEGER UNIQUE REFERENCES bouts(id),  -- NULL until its round starts
  UNIQUE (league_id, left_id, right_id),
  CHECK (left_id <> right_id)
) STRICT;
CREATE INDEX league_fixtures_by_round ON league_fixtures(league_id, round);

CREATE TRIGGER league_fixture_bout_once BEFORE UPDATE OF bout_id ON league_fixtures
WHEN OLD.bout_id IS NOT NULL
BEGIN
  SELECT RAISE(ABORT, 'a league fixture has its bout already');
END;
