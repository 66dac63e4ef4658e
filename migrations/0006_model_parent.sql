-- Issue 14: a remix records the model it was made from. `parent_id` is set
-- once, at upload, and never changes (models never change after upload); it
-- may name a retired model. The index serves a model's children, newest first.
ALTER TABLE models ADD COLUMN parent_id INTEGER REFERENCES models(id);
CREATE INDEX models_by_parent ON models(parent_id, id);
