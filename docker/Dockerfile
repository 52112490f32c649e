# One image for every windpitch service: `docker run windpitch plant`,
# `... controller`, `... monitor`, `... console`. Build from the repository's
# top: docker build -f docker/Dockerfile -t windpitch .
# (Where no registry is reachable, docker/make-base-image makes debian:bookworm.)

FROM debian:bookworm AS build
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config python3 file \
      libfastrtps-dev libfastcdr-dev fastddsgen cyclonedds-dev cyclonedds-tools \
      libcli11-dev nlohmann-json3-dev libeigen3-dev libyaml-cpp-dev libcpp-httplib-dev libtinyxml2-dev libspdlog-dev \
      libjs-chart.js \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
# The project's own package (cmake/install.cmake), as on any Debian host.
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DWINDPITCH_BUILD_TESTS=OFF \
 && cmake --build /build -j"$(nproc)" \
 && cpack -G DEB -B /packages --config /build/CPackConfig.cmake

# The run stage: the .deb installed, apt-get taking its dependencies from
# Debian's archive; curl for the console's health check.
FROM debian:bookworm
COPY --from=build /packages/windpitch_*.deb /tmp/
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends /tmp/windpitch_*.deb curl \
 && rm -rf /var/lib/apt/lists/* /tmp/windpitch_*.deb
# Not root: the user windpitch (uid 10001) owns its state, which named
# volumes take over on their first use (docker/docker-compose.yml).
RUN useradd --system --uid 10001 --user-group --home-dir /var/lib/windpitch --shell /usr/sbin/nologin windpitch \
 && mkdir -p /var/lib/windpitch/monitor /var/lib/windpitch/recordings \
 && chown -R windpitch:windpitch /var/lib/windpitch
USER windpitch
# Containers talk over the compose network, not loopback (config/dds/network).
ENV FASTRTPS_DEFAULT_PROFILES_FILE=/usr/share/windpitch/config/dds/network/fastdds.xml \
    CYCLONEDDS_URI=file:///usr/share/windpitch/config/dds/network/cyclonedds.xml
WORKDIR /var/lib/windpitch
ENTRYPOINT ["windpitch"]
CMD ["--help"]
