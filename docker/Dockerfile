# The server as the README runs it: Debian 12, the same setup script, a
# Release build, the project's own models seeded, the web client at /, the
# database on a volume.
# Build from the repository root: docker build -f docker/Dockerfile .
FROM debian:12
WORKDIR /src
COPY . .
RUN bash scripts/setup.sh \
 && cmake --preset release \
 && cmake --build --preset release --target sodasumo-server sodasumo \
 && rm -rf /var/lib/apt/lists/*
ENV SODASUMO_LISTEN=0.0.0.0:8080 \
    SODASUMO_DB=/data/sodasumo.db \
    SODASUMO_SEED_MODELS=/src/models \
    SODASUMO_WEB_ROOT=/src/web
VOLUME /data
EXPOSE 8080
STOPSIGNAL SIGTERM
CMD ["/src/build/release/server/sodasumo-server"]
