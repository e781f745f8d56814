# a3: `make run` and `make test` work on a fresh Debian 12 machine (they install what is missing).

BUILD   ?= build
ASAN    ?= build-asan
JOBS    ?= $(shell nproc)
CMAKE_FLAGS ?=
ifeq ($(CI),true)
  CMAKE_FLAGS += -DA3_WERROR=ON
endif

# Debian packages the build, the tests and the tools need.
PACKAGES = cmake g++ make pkg-config libeigen3-dev libgtest-dev libcli11-dev \
           freeglut3-dev libgl1-mesa-dev libgl1-mesa-dri libosmesa6-dev libstb-dev \
           xvfb xauth

.PHONY: all deps build test run sanitize clean

all: build

deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)
	@ln -sf $(BUILD)/a3-headless a3-headless
	@ln -sf $(BUILD)/a3 a3

test: deps
	$(MAKE) --no-print-directory build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# With a display: the window. Without one: a few headless frames of the cloth.
FRAMES ?= frames
run: deps
	$(MAKE) --no-print-directory build
	@if [ -n "$$DISPLAY" ]; then \
	  ./a3 r 0.01; \
	else \
	  mkdir -p $(FRAMES); \
	  ./a3-headless r 0.01 --system cloth --until 3 --hud --png $(FRAMES)/cloth-smooth.png && \
	  ./a3-headless r 0.01 --system cloth --until 3 --hud --wireframe \
	    --png $(FRAMES)/cloth-wireframe.png && \
	  ./a3-headless r 0.01 --system cloth --until 3 --fps 10 --size 400x300 \
	    --frames $(FRAMES)/cloth-series && \
	  echo "no display: rendered $(FRAMES)/cloth-smooth.png, $(FRAMES)/cloth-wireframe.png" \
	       "and $(FRAMES)/cloth-series/frame_*.png (open the window with a display, or under" \
	       "xvfb-run)"; \
	fi

sanitize: deps
	cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=Debug -DA3_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(ASAN) -j $(JOBS)
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD) $(ASAN) a3 a3-headless $(FRAMES)
