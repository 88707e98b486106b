# The two set-up commands of the README:
#   make demo   — a complete autonomous scanning mission on a built-in simulated building (THERMAL=1: with the
#                 thermal camera, a calibration mission first; adds thermal.ply, anomalies.json, orthoimages/;
#                 REPLAY=DIR [POSES=FILE] [GT=FILE]: the recorded scans of DIR replayed as one mission instead;
#                 TLS=1: the mission service reaches the other services over TLS with a throwaway CA)
#   make test   — every test: unit tests, the whole stack on loopback with PostgreSQL, independent gRPC clients
# Both install what they need (Debian packages, npm ci) when it is missing.
BUILD ?= build
JOBS ?= 2
WORLD ?= two_rooms
SEED ?= 1
PRESET ?=
STAY ?=
THERMAL ?=
TLS ?=
REPLAY ?=
POSES ?=
GT ?=
BUILD_TYPE ?= Release

.PHONY: all deps configure build node-deps web test fuzz sanitize unit-test demo bench format clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

tests/node/node_modules/.package-lock.json: tests/node/package.json tests/node/package-lock.json
	@cd tests/node && npm ci --no-audit --no-fund --loglevel=error

web/node_modules/.package-lock.json: web/package.json web/package-lock.json
	@cd web && npm ci --no-audit --no-fund --loglevel=error

tests/web/node_modules/.package-lock.json: tests/web/package.json tests/web/package-lock.json
	@cd tests/web && npm ci --no-audit --no-fund --loglevel=error

node-deps: deps tests/node/node_modules/.package-lock.json web/node_modules/.package-lock.json \
  tests/web/node_modules/.package-lock.json

# The dashboard (TypeScript + three.js, built by Vite into web/dist, which vantage-mission serves).
WEB_SOURCES := $(wildcard web/src/*) web/index.html web/vite.config.ts web/tsconfig.json web/package-lock.json
web/dist/index.html: web/node_modules/.package-lock.json $(WEB_SOURCES)
	@cd web && npm run --silent build

web: deps web/dist/index.html

# Tests run $(JOBS) at a time: each picks its own free loopback ports and starts its own PostgreSQL cluster. Then
# every libFuzzer target runs 20 s (scripts/fuzz.sh; its clang build is build-fuzz).
test: build node-deps web
	@cd $(BUILD) && ctest --output-on-failure --timeout 1800 -j$(JOBS)
	@FUZZ_SECONDS=20 JOBS=$(JOBS) bash scripts/fuzz.sh

# The libFuzzer targets of tests/fuzz under ASan + UBSan, FUZZ_SECONDS each; a finding stops with its input kept.
FUZZ_SECONDS ?= 60
fuzz: deps
	@FUZZ_SECONDS=$(FUZZ_SECONDS) JOBS=$(JOBS) bash scripts/fuzz.sh

# The unit and db tests under ASan + UBSan, in build-sanitize (scripts/sanitize.sh): not part of `make test`, whose
# CI budget a second full build does not fit.
sanitize: deps
	@JOBS=$(JOBS) bash scripts/sanitize.sh

# The tests that need no database, process or socket (tests/test_kinds.cmake): under a minute.
unit-test: build
	@cd $(BUILD) && ctest --output-on-failure -L '^unit$$'

demo: build web
	@bash scripts/demo.sh --world $(WORLD) --seed $(SEED) --build $(BUILD) $(if $(PRESET),--preset $(PRESET)) $(if $(REGISTRATION),--registration $(REGISTRATION)) $(if $(STAY),--stay) $(if $(filter 1 true yes,$(THERMAL)),--thermal) $(if $(filter 1 true yes,$(TLS)),--tls) $(if $(REPLAY),--replay $(REPLAY)) $(if $(POSES),--poses $(POSES)) $(if $(GT),--gt $(GT))

# The benchmark tables (minutes; run by hand, never part of `make test`).
bench: build
	@$(BUILD)/bin/sim_bench lab 3
	@$(BUILD)/bin/registration_bench
	@$(BUILD)/bin/nbv_mission_bench --worlds=lab --strategies=vantage,bimbot,random --seeds=1,2,3
	@$(BUILD)/bin/plane_map_bench --worlds=lab,basement,hall,narrow,tests/data/worlds/office_wing.obj --seeds=1 \
	  --csv=$(BUILD)/plane_map_bench.csv

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	@rm -rf $(BUILD)
