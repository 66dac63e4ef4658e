-- Issue 16: a running bout's lease. A worker that claims a bout records
-- itself (`lease_holder`, a node's id) and a deadline (UTC text, as 0001's
-- times); it renews the deadline while it plays. A bout still 'running' past
-- its deadline goes back to the queue, and a result is stored only from the
-- lease's holder, so a late worker can never overwrite anything. Both NULL
-- outside 'running'. The index serves the search for expired leases.
ALTER TABLE bouts ADD COLUMN lease_holder TEXT;
ALTER TABLE bouts ADD COLUMN lease_deadline TEXT;
CREATE INDEX bouts_leases ON bouts(lease_deadline) WHERE status = 'running';
