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
  mission:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-mission", "--listen", "0.0.0.0:50060", "--registration", "registration:50061",
              "--planner", "nbv:50062", "--thermal-model", "thermal-model:50063",
              "--service-token-file", "/run/secrets/service_token"]
    secrets: [service_token]
    environment:
      VANTAGE_DATABASE_URL: postgresql://vantage:vantage@postgres:5432/vantage
    depends_on:
      postgres: {condition: service_healthy}
    ports: ["127.0.0.1:50060:50060"]
  robot:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-agent", "--gateway", "mission:50060", "--robot-name", "sim-1", "--spool-dir", "/spool"]
    volumes: [spool:/spool]
volumes:
  pgdata:
  spool:
secrets:
  service_token: {environment: VANTAGE_SERVICE_TOKEN}
