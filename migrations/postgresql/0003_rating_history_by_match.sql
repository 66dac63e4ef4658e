-- The ladder's fact query asks, for every fact, whether its match has a
-- rating history point (pairings::active_facts). Without an index on the
-- match that is a scan of the whole history per fact, quadratic in the
-- ladder's age.
CREATE INDEX rating_history_by_match ON rating_history(match_id);
