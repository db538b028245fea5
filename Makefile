# Entry points of deck_landing (see README.md). Each target installs what is missing and builds the
# package in a catkin workspace of its own under $(BUILD_DIR) (git-ignored).
# SANITIZE=address,undefined builds and tests instrumented, in a workspace of its own;
# SANITIZE_SCOPE=core limits `make test` to the core gtests (what CI runs instrumented).
SANITIZE ?=
SANITIZE_SCOPE ?= all
BUILD_DIR ?= $(if $(SANITIZE),.build-sanitize,.build)
JOBS ?= 2
TEST_JOBS ?= 1

export BUILD_DIR JOBS TEST_JOBS SANITIZE SANITIZE_SCOPE
# Debian's ROS runs on /usr/bin/python3; another python3 first on PATH breaks catkin.
export PATH := /usr/bin:$(PATH)
export ROS_IP := 127.0.0.1

.PHONY: deps build test demo bench campaign envelope fuzz format clean

deps:
	@scripts/install_deps

build: deps
	@scripts/build

test: build
	@scripts/run_tests

bench: build
	@scripts/bench --publish

demo: build
	@scripts/demo

# Writes results/campaign/ and, unless QUICK=1, publishes docs/results/campaign.md and the
# README's results block.
campaign: build
	@scripts/campaign $(if $(filter 1,$(QUICK)),,--publish)

# The operating envelope (docs/campaign.md): each key of ENVELOPE_SWEEP alone from
# config/scenarios/envelope.yaml, TRIALS seeded landings per value (default 80: 73 all landed are
# needed for a 95% lower bound), JOBS at a time, 60 simulated seconds each at most;
# results/envelope/report.md. RESUME=1 keeps the trials already run.
ENVELOPE_SWEEP ?= --sweep 'wind.steady_mps[0]=0,0.25,0.5,0.75,1' \
                  --sweep 'faults.latency_s=0.1,0.15,0.2,0.25,0.3' \
                  --sweep 'faults.frame_drop_probability=0,0.1,0.2,0.3,0.4' \
                  --sweep 'deck.ship.forward_speed_mps=0,0.1,0.2,0.3,0.4' \
                  --sweep 'initial.position_m[1]=0,-1,-2,-3,-4'
envelope: build
	@TRIALS=$${TRIALS:-80} scripts/campaign --base config/scenarios/envelope.yaml --one-at-a-time \
	  --timeout-s 60 $(ENVELOPE_SWEEP) --out results/envelope $(if $(RESUME),--resume)

# SECONDS: wall time of the core harness (default 60); MESSAGES per mission input (default 10000).
fuzz: build
	@SECONDS_TO_FUZZ=$(SECONDS) MESSAGES=$(MESSAGES) SEED=$(SEED) scripts/fuzz

format:
	@find include src test -name '*.h' -o -name '*.cpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR)
