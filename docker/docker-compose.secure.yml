# DDS Security for the compose stack, on top of docker-compose.yml: every
# service on Cyclone DDS (mixed vendors cannot be secured: docs/security.md),
# each with only its own identity mounted read-only, from the directory
# scripts/make-security made (WINDPITCH_SECURITY_DIR, default docker/security):
#
#   scripts/make-security docker/security
#   docker-compose -f docker/docker-compose.yml -f docker/docker-compose.secure.yml up --build
#
# The health checks (windpitch health) read ServiceStatus with the service's
# own identity: every grant allows it (config/security/permissions.xml).
# The image runs as uid 10001: the identities must be readable by it
# (chown -R 10001 docker/security).
version: "3.7"

services:
  monitor:
    environment: {WINDPITCH_SECURE: /security/monitor}
    volumes: ["${WINDPITCH_SECURITY_DIR:-./security}/monitor:/security/monitor:ro"]

  recorder:  # reads what the monitor reads, with its identity
    environment: {WINDPITCH_SECURE: /security/monitor}
    volumes: ["${WINDPITCH_SECURITY_DIR:-./security}/monitor:/security/monitor:ro"]

  controller:
    command: [controller, --law, "${WINDPITCH_LAW:-mnacc}", --dds, cyclonedds]
    environment: {WINDPITCH_SECURE: /security/controller}
    volumes: ["${WINDPITCH_SECURITY_DIR:-./security}/controller:/security/controller:ro"]
    healthcheck:  # as without security, on Cyclone DDS, with the controller's identity
      test: [CMD, windpitch, health, controller, --dds, cyclonedds]

  plant:
    environment: {WINDPITCH_SECURE: /security/plant}
    volumes: ["${WINDPITCH_SECURITY_DIR:-./security}/plant:/security/plant:ro"]

  console:
    command: [console, --address, 0.0.0.0, --port, "8080", --dds, cyclonedds,
              --password-file, /run/secrets/console_password_hash,
              --allow-host, "127.0.0.1:${WINDPITCH_CONSOLE_PORT:-8080}",
              --allow-host, "localhost:${WINDPITCH_CONSOLE_PORT:-8080}"]
    environment: {WINDPITCH_SECURE: /security/operator}
    volumes: ["${WINDPITCH_SECURITY_DIR:-./security}/operator:/security/operator:ro"]
