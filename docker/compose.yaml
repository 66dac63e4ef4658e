# docker compose -f docker/compose.yaml up --build
services:
  sodasumo:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "8080:8080"
    volumes:
      - sodasumo-data:/data
    environment:
      SODASUMO_LOG_LEVEL: info
      # SODASUMO_ADMIN_TOKEN: set one to retire any model
    restart: unless-stopped
volumes:
  sodasumo-data:
