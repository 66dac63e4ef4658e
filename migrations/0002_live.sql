-- Broadcast bouts: played by a worker, then released to viewers at real-time
-- pace; the result is stored only when the broadcast ends (docs/live.md).
ALTER TABLE bouts ADD COLUMN live INTEGER NOT NULL DEFAULT 0 CHECK (live IN (0, 1));
