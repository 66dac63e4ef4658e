-- Issue 13: a ladder pairing is a fact. Bouts are deterministic and models
-- never change, so for the ladder's (rule set, seconds, engine version) each
-- unordered pair of models is played at most once, as one match. `pairings`
-- holds one row per such key (lo_id < hi_id), and the unique key refuses a
-- second; `matches.pairing_id` links a match to its pairing, and at most one
-- match per pairing is pending or done (unique partial index), so no code
-- path, restart or race can play a pairing twice. A match whose bout failed
-- is voided and its pairing goes back to 'open' until `attempts` reaches the
-- retry limit, then 'failed' (counts as nothing). Ratings are refitted from
-- all facts (server/src/rating/rating_fit); `rating_history` keeps each
-- model's rating right after each of its facts was fitted. docs/ladder.md.

CREATE TABLE pairings (
  id             INTEGER PRIMARY KEY,
  ruleset        TEXT NOT NULL,
  seconds        INTEGER NOT NULL,
  engine_version TEXT NOT NULL,
  lo_id          INTEGER NOT NULL REFERENCES models(id),
  hi_id          INTEGER NOT NULL REFERENCES models(id),
  status         TEXT NOT NULL DEFAULT 'booked'
                 CHECK (status IN ('booked', 'open', 'done', 'failed')),
  attempts       INTEGER NOT NULL DEFAULT 0,   -- matches booked for it
  match_id       INTEGER REFERENCES matches(id),  -- the pending attempt, or the fact
  lo_points      INTEGER,                      -- lo's match points
  outcome        REAL CHECK (outcome IN (0, 0.5, 1)),  -- for lo
  created        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  finished       TEXT,
  UNIQUE (ruleset, seconds, engine_version, lo_id, hi_id),
  CHECK (lo_id < hi_id),
  CHECK ((status = 'done') = (outcome IS NOT NULL))
) STRICT;
CREATE INDEX pairings_by_hi ON pairings(hi_id);

-- A fact, once known, never changes; a failed pairing stays failed.
CREATE TRIGGER pairings_settled_once BEFORE UPDATE ON pairings
WHEN OLD.status IN ('done', 'failed')
BEGIN
  SELECT RAISE(ABORT, 'a settled pairing cannot change');
END;

ALTER TABLE matches ADD COLUMN pairing_id INTEGER REFERENCES pairings(id);

CREATE TABLE rating_history (
  id          INTEGER PRIMARY KEY,
  model_id    INTEGER NOT NULL REFERENCES models(id),
  match_id    INTEGER NOT NULL REFERENCES matches(id),
  rating      REAL NOT NULL,
  uncertainty REAL NOT NULL,
  UNIQUE (model_id, match_id)
) STRICT;

ALTER TABLE models ADD COLUMN stale_facts INTEGER NOT NULL DEFAULT 0;

-- The old scheme's pending matches are dropped: the matchmaker books
-- whatever it still wants.
UPDATE bouts SET status = 'failed',
  error = 'cancelled: the ladder now plays each pairing once (migration 0005)',
  finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
WHERE status IN ('queued', 'running') AND match_id IN (SELECT id FROM matches WHERE status = 'pending');
UPDATE matches SET status = 'void', finished = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
WHERE status = 'pending';
UPDATE models SET placement_remaining = 0;

-- Repeated matches collapse to one fact per pairing: the first result. The
-- repeats stay readable, unlinked; the server logs any that disagree with
-- the fact (a determinism bug) when it starts.
INSERT INTO pairings(ruleset, seconds, engine_version, lo_id, hi_id, status, attempts, match_id,
                     lo_points, outcome, created, finished)
SELECT ruleset, seconds, engine_version, lo, hi, 'done', 1, id,
       CASE WHEN a_id = lo THEN a_points ELSE -a_points END,
       CASE WHEN a_id = lo THEN outcome ELSE 1 - outcome END, created, finished
FROM (SELECT m.id, m.a_id, m.a_points, m.outcome, m.created, m.finished, b.ruleset, b.seconds,
             b.engine_version, min(m.a_id, m.b_id) AS lo, max(m.a_id, m.b_id) AS hi,
             row_number() OVER (PARTITION BY b.ruleset, b.seconds, b.engine_version,
                                min(m.a_id, m.b_id), max(m.a_id, m.b_id) ORDER BY m.id) AS nth
      FROM matches m JOIN bouts b ON b.match_id = m.id AND b.leg = 1
      WHERE m.status = 'done' AND b.engine_version IS NOT NULL)
WHERE nth = 1;
UPDATE matches SET pairing_id = (SELECT p.id FROM pairings p WHERE p.match_id = matches.id)
WHERE id IN (SELECT match_id FROM pairings);

CREATE UNIQUE INDEX matches_one_per_pairing ON matches(pairing_id)
WHERE status IN ('pending', 'done');

-- Every new match is a pairing's, between the pairing's two models.
CREATE TRIGGER matches_belong_to_pairing BEFORE INSERT ON matches
WHEN NEW.pairing_id IS NULL OR NOT EXISTS (
  SELECT 1 FROM pairings p WHERE p.id = NEW.pairing_id
    AND p.lo_id = min(NEW.a_id, NEW.b_id) AND p.hi_id = max(NEW.a_id, NEW.b_id))
BEGIN
  SELECT RAISE(ABORT, 'a ladder match needs its pairing, between the same two models');
END;
