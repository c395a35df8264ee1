# The suite's entry points. `make reproduce` and `make test` work on a fresh machine.
PYTHON ?= /usr/bin/python3
MODELS_DIR ?= ../shared/models
FRAMES_DIR ?= ../shared/bench/frames
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

# Debian packages the suite builds and runs with; `make deps` installs the missing ones.
DEB_PACKAGES := cmake g++ make libeigen3-dev libassimp-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev

.PHONY: deps build test reproduce bench clean

deps:
	@missing=""; \
	for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed$$' || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "deps: all $(words $(DEB_PACKAGES)) packages present"; \
	else \
	  echo "deps: installing$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y --no-install-recommends $$missing; \
	fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: deps build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The first benchmark driver: RSS-CA on the shoot-1 frames of the torus knot and golf ball.
bench: build
	$(BUILD_DIR)/bin/bench-shoot --models_dir=$(MODELS_DIR) --frames=$(FRAMES_DIR)/shoot-1.json

reproduce: deps build bench

clean:
	rm -rf $(BUILD_DIR)
