-- Issue 16: when a broadcast bout's frames began to go out (UTC text, as
-- 0001's times). Every node that shows the bout plays it itself and paces its
-- frames from this time, so viewers on any node see the same frame at the
-- same moment; the result is stored once start + frames / 50 s has passed.
-- Written once by the lease's holder; a requeued bout keeps it, so a
-- broadcast resumes where it was rather than starting over.
ALTER TABLE bouts ADD COLUMN broadcast_start TEXT;
