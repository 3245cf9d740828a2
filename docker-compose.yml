# docker compose up --build  ->  SwarmAtlas on http://127.0.0.1:8000 with its data in ./data; the
# searches running ahead (HIL-NS, Automated archives) go to a Dask cluster of the same image:
#   docker compose up --build --scale worker=4      (one single-threaded worker per container)
# Renders and the playground stay in the app's own worker processes (SWARMATLAS_WORKERS).
# The sweep can use the same cluster from the host or the app container:
#   docker compose exec swarmatlas swarmatlas experiment automated --out /data/sweep \
#     --data-dir /data --scheduler tcp://scheduler:8786
# (untested here: the development machines have no Docker engine; see docs/install.md, "Docker")
x-image: &image # one image for the app, the scheduler and the workers (built once, cached)
  build: .
  image: swarmatlas:latest

services:
  scheduler:
    <<: *image
    command: ["dask", "scheduler", "--host", "0.0.0.0", "--port", "8786", "--no-dashboard"]
    environment:
      # one task per worker at a time: the scheduler's priority queue decides what runs next
      DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION: "1.0"
    healthcheck: # (replaces the image's check of the web server)
      test: ["CMD", "python", "-c", "import socket; socket.create_connection(('127.0.0.1', 8786), 3)"]
      interval: 10s
      timeout: 5s
      start_period: 20s
    restart: unless-stopped

  worker:
    <<: *image
    command: ["dask", "worker", "tcp://scheduler:8786", "--nthreads", "1", "--no-dashboard"]
    environment:
      # workers read weights files at the paths the app sends them: mount them at the same path
      # (e.g. ./weights:/weights:ro here and in the app, SWARMATLAS_RESNET_WEIGHTS=/weights/...)
      SWARMATLAS_TORCH_THREADS: "1"
    depends_on:
      scheduler:
        condition: service_healthy
    healthcheck:
      disable: true
    restart: unless-stopped

  swarmatlas:
    <<: *image
    ports:
      - "127.0.0.1:8000:8000"
    environment:
      SWARMATLAS_WORKERS: "2"
      SWARMATLAS_DASK_SCHEDULER: tcp://scheduler:8786
      # The server binds 0.0.0.0 inside the container, and refuses to do that without an admin
      # token unless told that the port is published on loopback only, which the "ports" line
      # above does (127.0.0.1:8000). Remove this line and set SWARMATLAS_ADMIN_TOKEN instead
      # before publishing the port on any other address (e.g. to run a study on a lab network).
      SWARMATLAS_PUBLISHED_ON_LOOPBACK: "1"
    volumes:
      - ./data:/data
    depends_on:
      scheduler:
        condition: service_healthy
      worker:
        condition: service_started
    restart: unless-stopped
