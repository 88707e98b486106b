#include "mission/store/migrations.hpp"

#include <spdlog/spdlog.h>

namespace vantage::mission {
namespace {

// Any constant shared by all replicas; "vantage-migrations" as a number.
constexpr long long kMigrationLockKey = 0x76616e7461676531LL;

const char* kInitialSchema = R"sql(
CREATE TABLE robots (
  robot_id     uuid PRIMARY KEY DEFAULT gen_random_uuid(),
  name         text NOT NULL UNIQUE,
  status       text NOT NULL DEFAULT 'registered',
  odometry     jsonb,
  created_at   timestamptz NOT NULL DEFAULT now(),
  last_seen_at timestamptz NOT NULL DEFAULT now()
);

CREATE TABLE missions (
  mission_id  uuid PRIMARY KEY DEFAULT gen_random_uuid(),
  robot_id    uuid NOT NULL REFERENCES robots(robot_id),
  name        text NOT NULL DEFAULT '',
  state       integer NOT NULL,
  phase       integer NOT NULL,
  settings    jsonb NOT NULL,
  stop_reason text NOT NULL DEFAULT '',
  created_at  timestamptz NOT NULL DEFAULT now(),
  updated_at  timestamptz NOT NULL DEFAULT now()
);
CREATE INDEX missions_robot ON missions(robot_id, created_at);

CREATE TABLE scans (
  scan_id       text PRIMARY KEY,
  mission_id    uuid NOT NULL REFERENCES missions(mission_id),
  robot_id      uuid NOT NULL REFERENCES robots(robot_id),
  sequence      integer NOT NULL,
  odometry_pose jsonb NOT NULL,
  true_pose     jsonb,
  scanner       jsonb NOT NULL,
  chunk_count   integer NOT NULL,
  point_count   bigint NOT NULL,
  complete      boolean NOT NULL DEFAULT false,
  stored_at     timestamptz
);
-- Only complete scans claim their place in the mission's order; an abandoned partial upload does not.
CREATE UNIQUE INDEX scans_mission_sequence ON scans(mission_id, sequence) WHERE complete;

CREATE TABLE scan_chunks (
  scan_id     text NOT NULL REFERENCES scans(scan_id) ON DELETE CASCADE,
  chunk_index integer NOT NULL,
  point_count integer NOT NULL,
  data        bytea NOT NULL,
  PRIMARY KEY (scan_id, chunk_index)
);

CREATE TABLE registrations (
  scan_id        text PRIMARY KEY REFERENCES scans(scan_id),
  mission_id     uuid NOT NULL REFERENCES missions(mission_id),
  estimated_pose jsonb NOT NULL,
  quality        jsonb NOT NULL,
  passed         boolean NOT NULL,
  registered_at  timestamptz NOT NULL DEFAULT now()
);

CREATE TABLE plans (
  plan_id    bigserial PRIMARY KEY,
  mission_id uuid NOT NULL REFERENCES missions(mission_id),
  after_scan integer NOT NULL,
  phase      integer NOT NULL,
  kind       text NOT NULL,
  stop       boolean NOT NULL,
  plan       jsonb NOT NULL,
  created_at timestamptz NOT NULL DEFAULT now(),
  UNIQUE (mission_id, after_scan, phase)
);

CREATE TABLE events (
  event_id   bigserial PRIMARY KEY,
  mission_id uuid NOT NULL REFERENCES missions(mission_id),
  type       text NOT NULL,
  payload    jsonb NOT NULL,
  state      integer NOT NULL,
  created_at timestamptz NOT NULL DEFAULT now()
);
CREATE INDEX events_mission ON events(mission_id, event_id);
)sql";

// The nbv service's whole map as Planner.GetMapSnapshot returns it (only that service reads `data`), the latest
// per mission: after a restart the planner is given it back (Planner.LoadMapSnapshot) and only the scans not in
// `scan_ids` are re-sent, instead of every scan of the mission.
const char* kMapSnapshots = R"sql(
CREATE TABLE map_snapshots (
  mission_id   uuid PRIMARY KEY REFERENCES missions(mission_id),
  scan_ids     text[] NOT NULL,
  resolution_m double precision NOT NULL,
  stats        jsonb NOT NULL,
  data         bytea NOT NULL,
  created_at   timestamptz NOT NULL DEFAULT now()
);
)sql";

// The thermal-model service's planes, the latest model per mission (the service keeps its map in memory only; after a
// restart it is re-sent the scans and rebuilds it). `planes` and `scans` are the model's counts, for psql.
const char* kPlaneModels = R"sql(
CREATE TABLE plane_models (
  mission_id uuid PRIMARY KEY REFERENCES missions(mission_id),
  planes     integer NOT NULL,
  scans      integer NOT NULL,
  model      jsonb NOT NULL,
  saved_at   timestamptz NOT NULL DEFAULT now()
);
)sql";

// The thermal camera's shots of each scan (MoPATD's 360° sweep), the encoded ThermalShot message as sent; a scan is
// complete only once every one of its `thermal_shot_count` shots is stored, like its chunks.
const char* kThermalShots = R"sql(
ALTER TABLE scans ADD COLUMN thermal_shot_count integer NOT NULL DEFAULT 0;
CREATE TABLE thermal_shots (
  scan_id    text NOT NULL REFERENCES scans(scan_id) ON DELETE CASCADE,
  shot_index integer NOT NULL,
  pan_deg    double precision NOT NULL,
  tilt_deg   double precision NOT NULL,
  time_s     double precision NOT NULL,
  width_px   integer NOT NULL,
  height_px  integer NOT NULL,
  data       bytea NOT NULL,
  stored_at  timestamptz NOT NULL DEFAULT now(),
  PRIMARY KEY (scan_id, shot_index)
);
)sql";

// Issue 11: each robot's thermal camera calibration (the latest calibration mission's; a new one replaces it) and
// each mission's thermal results (ThermalModel.GetThermal, the latest): the serialized protos, with their figures in
// columns for psql. The results hold PNGs and a cloud, so bytes, not JSON.
const char* kThermal = R"sql(
CREATE TABLE robot_calibrations (
  robot_id            uuid PRIMARY KEY REFERENCES robots(robot_id),
  mission_id          uuid REFERENCES missions(mission_id),
  reprojection_rms_px double precision NOT NULL,
  reprojection_max_px double precision NOT NULL,
  calibration         jsonb NOT NULL,
  saved_at            timestamptz NOT NULL DEFAULT now()
);
CREATE TABLE thermal_results (
  mission_id     uuid PRIMARY KEY REFERENCES missions(mission_id),
  scans          integer NOT NULL,
  anomalies      integer NOT NULL,
  sensed_share   double precision NOT NULL,
  results        bytea NOT NULL,
  saved_at       timestamptz NOT NULL DEFAULT now()
);
)sql";

// Issue 12: bearer tokens, kept as the hex of their SHA-256 digest (the token itself is shown once, at creation, and
// stored nowhere). A robot token is bound to one robot; the other roles to none.
const char* kTokens = R"sql(
CREATE TABLE tokens (
  token_id   uuid PRIMARY KEY DEFAULT gen_random_uuid(),
  digest     text NOT NULL UNIQUE CHECK (digest ~ '^[0-9a-f]{64}$'),
  role       text NOT NULL CHECK (role IN ('robot', 'operator', 'admin')),
  robot_id   uuid REFERENCES robots(robot_id),
  label      text NOT NULL DEFAULT '',
  created_at timestamptz NOT NULL DEFAULT now(),
  expires_at timestamptz,
  revoked_at timestamptz,
  CHECK ((role = 'robot') = (robot_id IS NOT NULL))
);
)sql";

}  // namespace

const std::vector<Migration>& Migrations() {
  static const std::vector<Migration> migrations = {
      {1, "robots, missions, scans, scan chunks, registrations, plans, events", kInitialSchema},
      {2, "scans awaiting processing are found by mission and order",
       "CREATE INDEX scans_mission_complete ON scans(mission_id, sequence) WHERE complete;"},
      {3, "registrations keep the pose-graph refined pose beside the sequential one",
       "ALTER TABLE registrations ADD COLUMN refined_pose jsonb, ADD COLUMN refined_at timestamptz;"},
      {4, "the latest occupancy map snapshot per mission, so a restarted planner resumes from it", kMapSnapshots},
      {5, "scans carry the motion the robot's IMU measured since its previous scan",
       "ALTER TABLE scans ADD COLUMN imu_motion jsonb, ADD COLUMN imu_motion_from_scan_id text;"},
      {6, "the latest plane model (the thermal-model service's structural planes) per mission", kPlaneModels},
      {7, "the thermal shots of each scan, and how many a scan has", kThermalShots},
      {8, "each robot's thermal camera calibration and each mission's latest thermal results", kThermal},
      {9, "bearer tokens as SHA-256 digests, with role, robot, expiry and revocation", kTokens},
  };
  return migrations;
}

int ApplyMigrations(pqxx::connection& connection) {
  int applied = 0;
  for (const Migration& migration : Migrations()) {
    pqxx::work tx(connection);
    tx.exec_params("SELECT pg_advisory_xact_lock($1)", kMigrationLockKey);
    tx.exec(
        "CREATE TABLE IF NOT EXISTS schema_migrations (version integer PRIMARY KEY, description text NOT NULL, "
        "applied_at timestamptz NOT NULL DEFAULT now())");
    if (!tx.exec_params("SELECT 1 FROM schema_migrations WHERE version = $1", migration.version).empty()) continue;
    tx.exec(migration.sql);
    tx.exec_params("INSERT INTO schema_migrations (version, description) VALUES ($1, $2)", migration.version,
                   migration.description);
    tx.commit();
    spdlog::info("event=migration_applied version={} description=\"{}\"", migration.version, migration.description);
    ++applied;
  }
  return applied;
}

}  // namespace vantage::mission
