// The store's schema as ordered migrations: migration i takes schema version i to i+1, written
// once per backend (the same tables, columns and constraints; each in its own dialect: SQLite's
// json_valid and WITHOUT ROWID, PostgreSQL's identity columns, BIGINT, DOUBLE PRECISION, BYTEA,
// and C collation where the store sorts text). Applied at open inside one write transaction;
// never edit a released migration, add one (to both lists).
#pragma once
#include <string_view>
#include <vector>

#include "db/sql.hpp"

namespace aspectlab::db {

inline const std::vector<std::string_view>& sqlite_migrations() {
  static const std::vector<std::string_view> m = {
      // 0 -> 1: models, experiments, trials, steps.
      R"sql(
CREATE TABLE models (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL,
  version     INTEGER NOT NULL CHECK (version >= 1),
  source      TEXT NOT NULL,
  body        TEXT NOT NULL CHECK (json_valid(body)),
  created_at  TEXT NOT NULL,
  UNIQUE (name, version)
);
CREATE TABLE experiments (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL,
  parameters  TEXT NOT NULL CHECK (json_valid(parameters)),
  status      TEXT NOT NULL CHECK (status IN ('RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  summary     TEXT CHECK (summary IS NULL OR json_valid(summary)),
  created_at  TEXT NOT NULL,
  ended_at    TEXT
);
CREATE TABLE trials (
  id            INTEGER PRIMARY KEY,
  experiment_id INTEGER REFERENCES experiments(id) ON DELETE CASCADE,
  model_id      INTEGER REFERENCES models(id),
  scenario      TEXT NOT NULL,
  planner       TEXT NOT NULL,
  parameters    TEXT NOT NULL CHECK (json_valid(parameters)),
  root_seed     INTEGER NOT NULL CHECK (root_seed >= 0),
  git_version   TEXT NOT NULL,
  host          TEXT NOT NULL,
  runner_pid    INTEGER NOT NULL,
  status        TEXT NOT NULL CHECK (status IN ('RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  status_detail TEXT,
  started_at    TEXT NOT NULL,
  ended_at      TEXT,
  result        TEXT CHECK (result IS NULL OR json_valid(result))
);
CREATE INDEX trials_by_scenario ON trials (scenario, id);
CREATE INDEX trials_by_planner ON trials (planner, id);
CREATE INDEX trials_by_status ON trials (status, id);
CREATE INDEX trials_by_experiment ON trials (experiment_id, id);
CREATE TABLE trial_steps (
  trial_id    INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  step_index  INTEGER NOT NULL CHECK (step_index >= 0),
  action      TEXT,
  data        TEXT NOT NULL CHECK (json_valid(data)),
  created_at  TEXT NOT NULL,
  PRIMARY KEY (trial_id, step_index)
) WITHOUT ROWID;
)sql",
      // 1 -> 2: solved POMDP policies, cached per model version, task and solver settings.
      R"sql(
CREATE TABLE policies (
  id          INTEGER PRIMARY KEY,
  model_id    INTEGER NOT NULL REFERENCES models(id),
  task        TEXT NOT NULL CHECK (json_valid(task)),
  solver      TEXT NOT NULL CHECK (json_valid(solver)),
  lower       REAL NOT NULL,
  upper       REAL NOT NULL,
  body        TEXT NOT NULL CHECK (json_valid(body)),
  created_at  TEXT NOT NULL,
  UNIQUE (model_id, task, solver)
);
)sql",
      // 2 -> 3: what skills learned across trials (sim/skill_memory.hpp), one row per saved version.
      R"sql(
CREATE TABLE skill_memories (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL,
  body        TEXT NOT NULL CHECK (json_valid(body)),
  created_at  TEXT NOT NULL
);
CREATE INDEX skill_memories_by_name ON skill_memories (name, id);
)sql",
      // 3 -> 4: the server's tasks, kept from the moment they are accepted; AUTOINCREMENT so an
      // id is never given twice, even after the newest task is gone.
      R"sql(
CREATE TABLE tasks (
  id          INTEGER PRIMARY KEY AUTOINCREMENT,
  kind        TEXT NOT NULL,
  request     TEXT NOT NULL CHECK (json_valid(request)),
  status      TEXT NOT NULL CHECK (status IN ('QUEUED','RUNNING','SUCCEEDED','FAILED','CANCELLED')),
  trial_id    INTEGER,
  progress    TEXT NOT NULL CHECK (json_valid(progress)),
  error       TEXT NOT NULL CHECK (json_valid(error)),
  result      TEXT NOT NULL CHECK (json_valid(result)),
  created_at  TEXT NOT NULL,
  started_at  TEXT,
  ended_at    TEXT
);
)sql",
      // 4 -> 5: who runs a trial, beyond its pid (which a restarted container gives again): the
      // boot, the pid and the process's start time (db/store.cpp, process_identity).
      R"sql(
ALTER TABLE trials ADD COLUMN runner TEXT;
)sql",
      // 5 -> 6: a sim trial's camera frames and scene, so a stored trial replays them (MCAP
      // export): the JPEG as streamed, the tags it shows, the bodies' poses as SceneUpdate entities.
      R"sql(
CREATE TABLE trial_frames (
  trial_id     INTEGER NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  frame_index  INTEGER NOT NULL CHECK (frame_index >= 0),
  step_index   INTEGER NOT NULL CHECK (step_index >= 0),
  sim_time_s   REAL NOT NULL,
  jpeg         BLOB NOT NULL,
  tags         TEXT NOT NULL CHECK (json_valid(tags)),
  scene        TEXT NOT NULL CHECK (json_valid(scene)),
  PRIMARY KEY (trial_id, frame_index)
) WITHOUT ROWID;
)sql",
      // 6 -> 7: sharded experiments (docs/architecture.md, "Sweeps"): an experiment's key, each
      // trial's place in its batch (a shard runs the places k with k mod n = i; one place is one
      // trial), and the shards with their runners and their own findings.
      R"sql(
ALTER TABLE experiments ADD COLUMN key TEXT;
CREATE UNIQUE INDEX experiments_by_key ON experiments (key);
ALTER TABLE trials ADD COLUMN trial_index INTEGER CHECK (trial_index >= 0);
CREATE UNIQUE INDEX trials_by_place ON trials (experiment_id, trial_index);
CREATE TABLE experiment_shards (
  experiment_id INTEGER NOT NULL REFERENCES experiments(id) ON DELETE CASCADE,
  shard_index   INTEGER NOT NULL CHECK (shard_index >= 0),
  shard_count   INTEGER NOT NULL CHECK (shard_count >= 1 AND shard_index < shard_count),
  status        TEXT NOT NULL CHECK (status IN ('RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  status_detail TEXT,
  host          TEXT NOT NULL,
  runner_pid    INTEGER NOT NULL,
  runner        TEXT NOT NULL,
  summary       TEXT CHECK (summary IS NULL OR json_valid(summary)),
  started_at    TEXT NOT NULL,
  ended_at      TEXT,
  PRIMARY KEY (experiment_id, shard_index)
) WITHOUT ROWID;
)sql",
      // 7 -> 8: sweeps (app/sweep.hpp): the grid as given, the engine, the scheduler's job ids.
      R"sql(
CREATE TABLE sweeps (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL,
  spec        TEXT NOT NULL CHECK (json_valid(spec)),
  engine      TEXT NOT NULL CHECK (engine IN ('local', 'slurm')),
  jobs        TEXT NOT NULL CHECK (json_valid(jobs)),
  created_at  TEXT NOT NULL
);
)sql",
  };
  return m;
}

inline const std::vector<std::string_view>& postgres_migrations() {
  static const std::vector<std::string_view> m = {
      // 0 -> 1: models, experiments, trials, steps.
      R"sql(
CREATE TABLE models (
  id          BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY,
  name        TEXT COLLATE "C" NOT NULL,
  version     INTEGER NOT NULL CHECK (version >= 1),
  source      TEXT NOT NULL,
  body        TEXT NOT NULL CHECK (body::json IS NOT NULL),
  created_at  TEXT NOT NULL,
  UNIQUE (name, version)
);
CREATE TABLE experiments (
  id          BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY,
  name        TEXT NOT NULL,
  parameters  TEXT NOT NULL CHECK (parameters::json IS NOT NULL),
  status      TEXT NOT NULL CHECK (status IN ('RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  summary     TEXT CHECK (summary IS NULL OR summary::json IS NOT NULL),
  created_at  TEXT NOT NULL,
  ended_at    TEXT
);
CREATE TABLE trials (
  id            BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY,
  experiment_id BIGINT REFERENCES experiments(id) ON DELETE CASCADE,
  model_id      BIGINT REFERENCES models(id),
  scenario      TEXT NOT NULL,
  planner       TEXT NOT NULL,
  parameters    TEXT NOT NULL CHECK (parameters::json IS NOT NULL),
  root_seed     BIGINT NOT NULL CHECK (root_seed >= 0),
  git_version   TEXT NOT NULL,
  host          TEXT NOT NULL,
  runner_pid    BIGINT NOT NULL,
  status        TEXT NOT NULL CHECK (status IN ('RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  status_detail TEXT,
  started_at    TEXT NOT NULL,
  ended_at      TEXT,
  result        TEXT CHECK (result IS NULL OR result::json IS NOT NULL)
);
CREATE INDEX trials_by_scenario ON trials (scenario, id);
CREATE INDEX trials_by_planner ON trials (planner, id);
CREATE INDEX trials_by_status ON trials (status, id);
CREATE INDEX trials_by_experiment ON trials (experiment_id, id);
CREATE TABLE trial_steps (
  trial_id    BIGINT NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  step_index  INTEGER NOT NULL CHECK (step_index >= 0),
  action      TEXT,
  data        TEXT NOT NULL CHECK (data::json IS NOT NULL),
  created_at  TEXT NOT NULL,
  PRIMARY KEY (trial_id, step_index)
);
)sql",
      // 1 -> 2: solved POMDP policies, cached per model version, task and solver settings.
      R"sql(
CREATE TABLE policies (
  id          BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY,
  model_id    BIGINT NOT NULL REFERENCES models(id),
  task        TEXT NOT NULL CHECK (task::json IS NOT NULL),
  solver      TEXT NOT NULL CHECK (solver::json IS NOT NULL),
  lower       DOUBLE PRECISION NOT NULL,
  upper       DOUBLE PRECISION NOT NULL,
  body        TEXT NOT NULL CHECK (body::json IS NOT NULL),
  created_at  TEXT NOT NULL,
  UNIQUE (model_id, task, solver)
);
)sql",
      // 2 -> 3: what skills learned across trials, one row per saved version.
      R"sql(
CREATE TABLE skill_memories (
  id          BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY,
  name        TEXT NOT NULL,
  body        TEXT NOT NULL CHECK (body::json IS NOT NULL),
  created_at  TEXT NOT NULL
);
CREATE INDEX skill_memories_by_name ON skill_memories (name, id);
)sql",
      // 3 -> 4: the server's tasks; an identity never gives an id twice.
      R"sql(
CREATE TABLE tasks (
  id          BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY,
  kind        TEXT NOT NULL,
  request     TEXT NOT NULL CHECK (request::json IS NOT NULL),
  status      TEXT NOT NULL CHECK (status IN ('QUEUED','RUNNING','SUCCEEDED','FAILED','CANCELLED')),
  trial_id    BIGINT,
  progress    TEXT NOT NULL CHECK (progress::json IS NOT NULL),
  error       TEXT NOT NULL CHECK (error::json IS NOT NULL),
  result      TEXT NOT NULL CHECK (result::json IS NOT NULL),
  created_at  TEXT NOT NULL,
  started_at  TEXT,
  ended_at    TEXT
);
)sql",
      // 4 -> 5: who runs a trial, beyond its pid.
      R"sql(
ALTER TABLE trials ADD COLUMN runner TEXT;
)sql",
      // 5 -> 6: a sim trial's camera frames and scene.
      R"sql(
CREATE TABLE trial_frames (
  trial_id     BIGINT NOT NULL REFERENCES trials(id) ON DELETE CASCADE,
  frame_index  INTEGER NOT NULL CHECK (frame_index >= 0),
  step_index   INTEGER NOT NULL CHECK (step_index >= 0),
  sim_time_s   DOUBLE PRECISION NOT NULL,
  jpeg         BYTEA NOT NULL,
  tags         TEXT NOT NULL CHECK (tags::json IS NOT NULL),
  scene        TEXT NOT NULL CHECK (scene::json IS NOT NULL),
  PRIMARY KEY (trial_id, frame_index)
);
)sql",
      // 6 -> 7: sharded experiments.
      R"sql(
ALTER TABLE experiments ADD COLUMN key TEXT;
CREATE UNIQUE INDEX experiments_by_key ON experiments (key);
ALTER TABLE trials ADD COLUMN trial_index INTEGER CHECK (trial_index >= 0);
CREATE UNIQUE INDEX trials_by_place ON trials (experiment_id, trial_index);
CREATE TABLE experiment_shards (
  experiment_id BIGINT NOT NULL REFERENCES experiments(id) ON DELETE CASCADE,
  shard_index   INTEGER NOT NULL CHECK (shard_index >= 0),
  shard_count   INTEGER NOT NULL CHECK (shard_count >= 1 AND shard_index < shard_count),
  status        TEXT NOT NULL CHECK (status IN ('RUNNING', 'SUCCEEDED', 'FAILED', 'CANCELLED')),
  status_detail TEXT,
  host          TEXT NOT NULL,
  runner_pid    BIGINT NOT NULL,
  runner        TEXT NOT NULL,
  summary       TEXT CHECK (summary IS NULL OR summary::json IS NOT NULL),
  started_at    TEXT NOT NULL,
  ended_at      TEXT,
  PRIMARY KEY (experiment_id, shard_index)
);
)sql",
      // 7 -> 8: sweeps.
      R"sql(
CREATE TABLE sweeps (
  id          BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY,
  name        TEXT NOT NULL,
  spec        TEXT NOT NULL CHECK (spec::json IS NOT NULL),
  engine      TEXT NOT NULL CHECK (engine IN ('local', 'slurm')),
  jobs        TEXT NOT NULL CHECK (jobs::json IS NOT NULL),
  created_at  TEXT NOT NULL
);
)sql",
  };
  return m;
}

inline const std::vector<std::string_view>& migrations(Dialect d) {
  return d == Dialect::Sqlite ? sqlite_migrations() : postgres_migrations();
}

}  // namespace aspectlab::db
