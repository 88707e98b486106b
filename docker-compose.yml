# The whole stack in containers: PostgreSQL, the four cloud services and one simulated robot.
#   VANTAGE_SERVICE_TOKEN=$(openssl rand -hex 32) docker compose up --build
# The service token (role `service`: the mission service calling registration, nbv and thermal-model) reaches each
# container as the file /run/secrets/service_token, never on a command line.
services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: vantage
      POSTGRES_PASSWORD: vantage
      POSTGRES_DB: vantage
    volumes: [pgdata:/var/lib/postgresql/data]
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "vantage"]
      interval: 2s
  registration:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-registration", "--listen", "0.0.0.0:50061", "--service-token-file", "/run/secrets/service_token"]
    secrets: [service_token]
  nbv:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-nbv", "--listen", "0.0.0.0:50062", "--service-token-file", "/run/secrets/service_token"]
    secrets: [service_token]
  thermal-model:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-thermal-model", "--listen", "0.0.0.0:50063", "--service-token-file", "/run/secrets/service_token"]
    secrets: [service_token]
  # Tokens (README "Tokens"): a random bootstrap admin token in the secrets volume, made once, read by the mission
  # service at start-up; with it, the robot's token, once the mission service answers. None on a command line.
  admin-token:
    build: {context: ., dockerfile: deploy/Dockerfile}
    user: "0:0"
    entrypoint: ["sh", "-c", "umask 077; [ -s /secrets/admin.token ] || printf 'vtk_%s' \"$$(od -An -N32 -tx1 /dev/urandom | tr -d ' \\n')\" > /secrets/admin.token; chown -R 65532:65532 /secrets"]
    volumes: [secrets:/secrets]
  mission:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-mission", "--listen", "0.0.0.0:50060", "--registration", "registration:50061",
              "--planner", "nbv:50062", "--thermal-model", "thermal-model:50063",
              "--service-token-file", "/run/secrets/service_token"]
    secrets: [service_token]
    environment:
      VANTAGE_DATABASE_URL: postgresql://vantage:vantage@postgres:5432/vantage
      VANTAGE_ADMIN_TOKEN_FILE: /secrets/admin.token
    volumes: [secrets:/secrets:ro]
    depends_on:
      postgres: {condition: service_healthy}
      admin-token: {condition: service_completed_successfully}
    ports: ["127.0.0.1:50060:50060"]
  robot-token:
    build: {context: ., dockerfile: deploy/Dockerfile}
    entrypoint: ["sh", "-c", "[ -s /secrets/robot-sim-1.token ] || until vantage-ctl token create --fleet mission:50060 --role robot --robot-name sim-1 --label compose --out /secrets/robot-sim-1.token; do sleep 1; done"]
    environment:
      VANTAGE_TOKEN_FILE: /secrets/admin.token
    volumes: [secrets:/secrets]
    depends_on:
      mission: {condition: service_started}
  robot:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-agent", "--gateway", "mission:50060", "--robot-name", "sim-1", "--spool-dir", "/spool"]
    environment:
      VANTAGE_ROBOT_TOKEN_FILE: /secrets/robot-sim-1.token
    volumes: [spool:/spool, secrets:/secrets:ro]
    depends_on:
      robot-token: {condition: service_completed_successfully}
volumes:
  pgdata:
  spool:
  secrets:
secrets:
  service_token: {environment: VANTAGE_SERVICE_TOKEN}
