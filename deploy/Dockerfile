# One image for every Vantage process (the entrypoint picks the binary): build stage with Debian's toolchain and
# -dev packages, runtime stage with the shared libraries only.
FROM debian:bookworm AS build
WORKDIR /src
COPY scripts/install-deps.sh scripts/
RUN bash scripts/install-deps.sh
COPY . .
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVANTAGE_WERROR=OFF && cmake --build build -j"$(nproc)"

FROM debian:bookworm
RUN apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libspdlog1.10 libzstd1 libtbb12 liboctomap1.9 libembree3-3 libpqxx-6.4 \
      libpcl-common1.13 libpcl-filters1.13 libpcl-search1.13 libpcl-kdtree1.13 libpcl-registration1.13 libpcl-io1.13 \
      libassimp5 \
      ca-certificates && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/bin/vantage-* /usr/local/bin/
USER 65532:65532
