-- The ladder: accounts, immutable model versions, two-bout matches, and bouts,
-- which double as the work queue (status 'queued' -> 'running' -> 'done' | 'failed').
-- Times are ISO 8601 UTC strings with milliseconds, so they also sort as text.

CREATE TABLE accounts (
  id         INTEGER PRIMARY KEY,
  name       TEXT NOT NULL UNIQUE,
  token_hash BLOB NOT NULL UNIQUE,          -- SHA-256 of the bearer token
  created    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;

CREATE TABLE models (
  id                  INTEGER PRIMARY KEY,
  owner_id            INTEGER NOT NULL REFERENCES accounts(id),
  name                TEXT NOT NULL,
  xml                 TEXT NOT NULL,          -- the upload, byte for byte
  canonical_hash      TEXT NOT NULL UNIQUE,
  masses              INTEGER NOT NULL,
  springs             INTEGER NOT NULL,
  muscles             INTEGER NOT NULL,
  natural_direction   INTEGER CHECK (natural_direction IN (-1, 1)),  -- cached solo run
  created             TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  retired             TEXT,                   -- NULL while the model is on the ladder
  rating              REAL NOT NULL,
  deviation           REAL NOT NULL,
  volatility          REAL NOT NULL,
  matches             INTEGER NOT NULL DEFAULT 0,
  wins                INTEGER NOT NULL DEFAULT 0,
  draws               INTEGER NOT NULL DEFAULT 0,
  losses              INTEGER NOT NULL DEFAULT 0,
  placement_remaining INTEGER NOT NULL DEFAULT 0
) STRICT;
CREATE INDEX models_by_owner ON models(owner_id, created);

-- A rated match: leg 1 puts a on the left, leg 2 swaps sides.
CREATE TABLE matches (
  id        INTEGER PRIMARY KEY,
  kind      TEXT NOT NULL CHECK (kind IN ('placement', 'ladder')),
  a_id      INTEGER NOT NULL REFERENCES models(id),
  b_id      INTEGER NOT NULL REFERENCES models(id),
  status    TEXT NOT NULL DEFAULT 'pending' CHECK (status IN ('pending', 'done', 'void')),
  a_points  INTEGER,                          -- a's score in leg 1 minus b's in leg 2
  outcome   REAL CHECK (outcome IN (0, 0.5, 1)),  -- for a
  a_rating_before REAL, a_deviation_before REAL, a_rating_after REAL, a_deviation_after REAL,
  b_rating_before REAL, b_deviation_before REAL, b_rating_after REAL, b_deviation_after REAL,
  created   TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  finished  TEXT,
  CHECK (a_id <> b_id)
) STRICT;
CREATE INDEX matches_by_a ON matches(a_id, id);
CREATE INDEX matches_by_b ON matches(b_id, id);
CREATE INDEX matches_pending ON matches(status) WHERE status = 'pending';

CREATE TABLE bouts (
  id             INTEGER PRIMARY KEY,
  kind           TEXT NOT NULL CHECK (kind IN ('challenge', 'placement', 'ladder', 'league')),
  match_id       INTEGER REFERENCES matches(id),
  leg            INTEGER CHECK (leg IN (1, 2)),
  priority       INTEGER NOT NULL,            -- lower is claimed first
  left_id        INTEGER NOT NULL REFERENCES models(id),
  right_id       INTEGER NOT NULL REFERENCES models(id),
  ruleset        TEXT NOT NULL,
  seconds        INTEGER NOT NULL,
  left_dir       TEXT NOT NULL,
  right_dir      TEXT NOT NULL,
  requested_by   INTEGER REFERENCES accounts(id),
  status         TEXT NOT NULL DEFAULT 'queued'
                 CHECK (status IN ('queued', 'running', 'done', 'failed')),
  attempts       INTEGER NOT NULL DEFAULT 0,  -- claims, counting those a crash interrupted
  created        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  started        TEXT,
  finished       TEXT,
  engine_version TEXT,
  score          INTEGER,
  winner         TEXT CHECK (winner IN ('left', 'right', 'draw')),
  frames         INTEGER,
  contact_frame  INTEGER,
  contact_x      REAL,
  trajectory_hash TEXT,
  left_inverted  INTEGER, left_mirrored INTEGER,
  right_inverted INTEGER, right_mirrored INTEGER,
  tunnelled      INTEGER,
  error          TEXT
) STRICT;
CREATE INDEX bouts_queue ON bouts(priority, id) WHERE status = 'queued';
CREATE INDEX bouts_by_left ON bouts(left_id, id);
CREATE INDEX bouts_by_right ON bouts(right_id, id);
CREATE INDEX bouts_by_match ON bouts(match_id);

-- A result is written once: a finished bout never changes again.
CREATE TRIGGER bouts_finished_once BEFORE UPDATE ON bouts
WHEN OLD.status IN ('done', 'failed')
BEGIN
  SELECT RAISE(ABORT, 'a finished bout cannot change');
END;
