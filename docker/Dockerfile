# One image for every windpitch service: `docker run windpitch plant`,
# `... controller`, `... monitor`, `... console`. Build from the repository's
# top: docker build -f docker/Dockerfile -t windpitch .
# (Where no registry is reachable, docker/make-base-image makes debian:bookworm.)

FROM debian:bookworm AS build
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config python3 \
      libfastrtps-dev libfastcdr-dev fastddsgen cyclonedds-dev cyclonedds-tools \
      libcli11-dev nlohmann-json3-dev libeigen3-dev libyaml-cpp-dev libcpp-httplib-dev libtinyxml2-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DWINDPITCH_BUILD_TESTS=OFF \
 && cmake --build /build --target windpitch -j"$(nproc)"

# The run stage: the runtime libraries only.
FROM debian:bookworm
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libddsc0debian libyaml-cpp0.7 libcpp-httplib0.11 libtinyxml2-9 curl \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /build/services/windpitch /usr/local/bin/windpitch
COPY config /usr/share/windpitch/config
COPY services/console/web /usr/share/windpitch/console
# Containers talk over the compose network, not loopback (config/dds/network).
ENV WINDPITCH_CONFIG_DIR=/usr/share/windpitch/config \
    WINDPITCH_CONSOLE_WEB=/usr/share/windpitch/console \
    FASTRTPS_DEFAULT_PROFILES_FILE=/usr/share/windpitch/config/dds/network/fastdds.xml \
    CYCLONEDDS_URI=file:///usr/share/windpitch/config/dds/network/cyclonedds.xml
WORKDIR /var/lib/windpitch
ENTRYPOINT ["windpitch"]
CMD ["--help"]
