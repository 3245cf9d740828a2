# docker compose up --build  ->  SwarmAtlas on http://127.0.0.1:8000 with its data in ./data
# (untested here: the development machines have no Docker engine; see README, "Docker")
services:
  swarmatlas:
    build: .
    image: swarmatlas:latest
    ports:
      - "127.0.0.1:8000:8000"
    environment:
      SWARMATLAS_WORKERS: "2"
      # The server binds 0.0.0.0 inside the container, and refuses to do that without an admin
      # token unless told that the port is published on loopback only, which the "ports" line
      # above does (127.0.0.1:8000). Remove this line and set SWARMATLAS_ADMIN_TOKEN instead
      # before publishing the port on any other address (e.g. to run a study on a lab network).
      SWARMATLAS_PUBLISHED_ON_LOOPBACK: "1"
    volumes:
      - ./data:/data
    restart: unless-stopped
