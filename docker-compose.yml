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
    volumes:
      - ./data:/data
    restart: unless-stopped
