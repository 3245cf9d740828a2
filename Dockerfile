# SwarmAtlas in one image: the built frontend served by `swarmatlas serve`, and the `dask`
# commands (the dask extra) that docker-compose.yml runs as the scheduler and worker services.
# Not built on the development machines (no Docker engine there); written for a host that has one:
#   docker compose up --build      ->  http://127.0.0.1:8000
# The server binds 0.0.0.0 in the container, which it refuses without an admin token unless
# SWARMATLAS_PUBLISHED_ON_LOOPBACK=1 says the port is published on 127.0.0.1 only: the compose
# file sets it. A bare `docker run` needs one of the two (-e SWARMATLAS_ADMIN_TOKEN=...).

FROM node:20-bookworm-slim AS frontend
WORKDIR /src
COPY package.json package-lock.json ./
RUN npm ci --no-audit --no-fund --loglevel=error
COPY frontend ./frontend
# vite writes the app into backend/swarmatlas/static (see frontend/vite.config.ts)
RUN mkdir -p backend/swarmatlas && npm run build

FROM python:3.11-slim-bookworm
ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    NUMBA_CACHE_DIR=/var/cache/numba \
    SWARMATLAS_DATA_DIR=/data \
    SWARMATLAS_HOST=0.0.0.0 \
    SWARMATLAS_PORT=8000
WORKDIR /app
COPY pyproject.toml README.md MANIFEST.in ./
# the build backend (pyproject.toml: backend-path), which refuses a wheel without the frontend
COPY scripts/wheel_backend.py ./scripts/
COPY backend ./backend
COPY --from=frontend /src/backend/swarmatlas/static ./backend/swarmatlas/static
RUN pip install --no-cache-dir ".[dask]" \
    && mkdir -p /data "$NUMBA_CACHE_DIR" \
    && useradd --create-home --uid 1000 swarm \
    && chown -R swarm /data "$NUMBA_CACHE_DIR"
USER swarm
# compile the numba kernels once at build time so the first request does not pay for it
RUN python -c "from swarmatlas.capability import PRESETS; from swarmatlas.workers.tasks import warm_up; warm_up(models=tuple(PRESETS)[1:]); from swarmatlas.learning import guided; guided.warm_up()"
VOLUME ["/data"]
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=60s \
  CMD python -c "import urllib.request,sys; urllib.request.urlopen('http://127.0.0.1:8000/api/health', timeout=4)" || exit 1
CMD ["swarmatlas", "serve", "--host", "0.0.0.0", "--port", "8000", "--data-dir", "/data"]
