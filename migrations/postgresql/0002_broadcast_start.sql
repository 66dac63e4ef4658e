-- Issue 16: when a broadcast bout's frames began to go out (UTC text, as the
-- other times). Every api node plays the bout itself and paces its frames
-- from this time; the result is stored once start + frames / 50 s has
-- passed. Written once by the lease's holder; a requeued bout keeps it, so a
-- broadcast resumes where it was rather than starting over.
ALTER TABLE bouts ADD COLUMN broadcast_start TEXT;
