# The coerce binary in a small image, for the Kubernetes Indexed Job (k8s/data-job.yaml).
#   docker build -f tools/cluster/k8s/Dockerfile -t REGISTRY/coerce:latest . && docker push REGISTRY/coerce:latest
FROM rust:1-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release -p coerce-cli && cp target/release/coerce /coerce

FROM debian:bookworm-slim
RUN apt-get update && apt-get install -y --no-install-recommends ca-certificates && rm -rf /var/lib/apt/lists/*
COPY --from=build /coerce /usr/local/bin/coerce
COPY tools/cluster/k8s/shard.sh /usr/local/bin/coerce-shard
ENTRYPOINT ["/usr/local/bin/coerce-shard"]
