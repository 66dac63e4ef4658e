# One server on PostgreSQL 15 (issue 16), beside compose.yaml's single
# process on SQLite:
#   docker compose -f docker/compose.postgres.yaml up --build
# The server migrates the database when it starts (migrations/postgresql/).
# Phase 2 adds --role api|worker; this file then grows to 2 api and 2 worker
# services on the same database (docs/scale.md).
services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: sodasumo
      POSTGRES_PASSWORD: sodasumo  # reachable only on the compose network
      POSTGRES_DB: sodasumo
    volumes:
      - sodasumo-postgres:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "sodasumo", "-d", "sodasumo"]
      interval: 2s
      timeout: 5s
      retries: 30
    restart: unless-stopped
  sodasumo:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    depends_on:
      postgres:
        condition: service_healthy
    ports:
      - "8080:8080"
    environment:
      SODASUMO_DB: postgresql://sodasumo:sodasumo@postgres:5432/sodasumo
      SODASUMO_LOG_LEVEL: info
    restart: unless-stopped
volumes:
  sodasumo-postgres:
