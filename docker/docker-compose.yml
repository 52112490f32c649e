# windpitch on one compose network: plant, controller, monitor and console,
# each in its own container from one image, the DDS vendors mixed across
# them. The console is published on 127.0.0.1 only.
#
#   docker compose -f docker/docker-compose.yml up --build      (Compose v2)
#   docker-compose -f docker/docker-compose.yml up --build      (Compose v1)
#
# DDS goes over the compose network with the profiles in config/dds/network
# (UDP only: no shared memory across containers), set in the image.
version: "3.7"

x-windpitch: &windpitch
  image: windpitch:latest
  build:
    context: ..
    dockerfile: docker/Dockerfile
  networks: [windpitch]
  init: true
  stop_grace_period: 10s

services:
  monitor:
    <<: *windpitch
    command: [monitor, --dds, cyclonedds, --journal, /var/lib/windpitch/alarms.jsonl,
              --report, /var/lib/windpitch/monitor-report.json]
    healthcheck:
      test: [CMD-SHELL, "test -f /var/lib/windpitch/alarms.jsonl"]
      interval: 5s
      retries: 6

  controller:
    <<: *windpitch
    command: [controller, --law, "${WINDPITCH_LAW:-mnacc}", --dds, fastdds]
    healthcheck:   # this container reaches the domain and hears the services announce
      test: [CMD, windpitch, echo, ServiceStatus, --count, "1", --timeout, "4"]
      interval: 10s

  plant:
    <<: *windpitch
    command: [plant, --scenario, "${WINDPITCH_SCENARIO:-scenarios/fault_free.yaml}", --dds, cyclonedds]
    depends_on: [controller, monitor]
    healthcheck:
      test: [CMD, windpitch, echo, PlantTruth, --count, "1", --timeout, "4", --dds, cyclonedds]
      interval: 10s

  # Off loopback (the compose network reaches it), so the operator's password
  # is required: its hash from `windpitch console --hash-password`, in the
  # file WINDPITCH_CONSOLE_PASSWORD_HASH names (docs/security.md). The host
  # names are those the browser uses through the published port.
  console:
    <<: *windpitch
    command: [console, --address, 0.0.0.0, --port, "8080", --dds, fastdds,
              --password-file, /run/secrets/console_password_hash,
              --allow-host, "127.0.0.1:${WINDPITCH_CONSOLE_PORT:-8080}",
              --allow-host, "localhost:${WINDPITCH_CONSOLE_PORT:-8080}"]
    ports: ["127.0.0.1:${WINDPITCH_CONSOLE_PORT:-8080}:8080"]
    secrets: [console_password_hash]
    healthcheck:  # up: it answers, and asks for the password
      test: [CMD-SHELL, "curl -s -o /dev/null -w '%{http_code}' http://127.0.0.1:8080/ | grep -qx 401"]
      interval: 5s
      retries: 6

secrets:
  console_password_hash:
    file: "${WINDPITCH_CONSOLE_PASSWORD_HASH:-./console-password.hash}"

networks:
  windpitch:
    driver: bridge
