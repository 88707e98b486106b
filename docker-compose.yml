# The whole stack in containers: PostgreSQL, the four cloud services and one simulated robot.
# docker compose up --build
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
    command: ["vantage-registration", "--listen", "0.0.0.0:50061"]
  nbv:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-nbv", "--listen", "0.0.0.0:50062"]
  thermal-model:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-thermal-model", "--listen", "0.0.0.0:50063"]
  mission:
    build: {context: ., dockerfile: deploy/Dockerfile}
    command: ["vantage-mission", "--listen", "0.0.0.0:50060", "--registration", "registration:50061",
              "--planner", "nbv:50062", "--thermal-model", "thermal-model:50063"]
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
