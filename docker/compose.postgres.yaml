# A fleet on PostgreSQL 15 (issue 16, docs/scale.md "Running a fleet"):
# 2 api nodes (ports 8080 and 8081) and 2 workers on one database.
#   docker compose -f docker/compose.postgres.yaml up --build
# The first node up migrates the database (migrations/postgresql/); the
# others wait on the migration lock and find nothing to do. Any number of
# api or worker services may be added (`--scale worker=4`); a load balancer
# in front of the api nodes is the operator's (any one will do: the nodes
# share nothing but the database).
x-sodasumo: &sodasumo
  build:
    context: ..
    dockerfile: docker/Dockerfile
  depends_on:
    postgres:
      condition: service_healthy
  restart: unless-stopped
x-env: &env
  SODASUMO_DB: postgresql://sodasumo:sodasumo@postgres:5432/sodasumo
  SODASUMO_LOG_LEVEL: info
  SODASUMO_LEASE_SECONDS: "30"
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
  api-1:
    <<: *sodasumo
    ports: ["8080:8080"]
    environment:
      <<: *env
      SODASUMO_ROLE: api
      SODASUMO_NODE_NAME: api-1
  api-2:
    <<: *sodasumo
    ports: ["8081:8080"]
    environment:
      <<: *env
      SODASUMO_ROLE: api
      SODASUMO_NODE_NAME: api-2
  worker:
    <<: *sodasumo
    deploy:
      replicas: 2
    environment:
      <<: *env
      SODASUMO_ROLE: worker  # node name: the container's host name
volumes:
  sodasumo-postgres:
