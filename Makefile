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
           nlohmann-json3-dev libbenchmark-dev clang clang-format libclang-rt-14-dev \
           freeglut3-dev libgl1-mesa-dev libgl1-mesa-dri libosmesa6-dev libstb-dev \
           xvfb xauth libboost-dev gnuplot-nox libbullet-dev libimgui-dev

.PHONY: all deps build build-all test clang core-only format format-check run sanitize tsan stability clean fuzz fuzz-build fuzz-seeds scenes bench bench-quick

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

# The two executables only; `make test` and `make bench` build the rest.
build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target a3 a3-headless
	@ln -sf $(BUILD)/a3-headless a3-headless
	@ln -sf $(BUILD)/a3 a3

# Everything: the library, the executables, every test and benchmark.
build-all: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)
	@ln -sf $(BUILD)/a3-headless a3-headless
	@ln -sf $(BUILD)/a3 a3

test: deps
	$(MAKE) --no-print-directory build-all
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	@if command -v clang++ >/dev/null 2>&1; then \
	  $(MAKE) --no-print-directory fuzz; \
	else echo "clang++ not found: scene parser fuzzing skipped"; fi
	$(MAKE) --no-print-directory bench-quick

# Work-precision study: CSV, Markdown, one figure per system, the performance targets, Bullet's
# cloth beside a3's, first, so that the targets take its table (docs/work-precision/; a3-targets
# alone takes about 10 minutes on 2 cores, its load test 3 of them).
BULLET_PEER = $(BUILD)/bench/a3-bullet-peer
NO_BULLET_PEER = echo "$(BULLET_PEER) not built (Bullet was not found when $(BUILD) was \
  configured; after make deps, run cmake $(BUILD) to configure it again)"
bench: deps
	$(MAKE) --no-print-directory build-all
	$(BUILD)/bench/a3-work-precision --out docs/work-precision --plot-dir $(BUILD)/work-precision --png
	@if [ -x $(BULLET_PEER) ]; then \
	  echo "$(BULLET_PEER) --out docs/work-precision/bullet.md"; \
	  $(BULLET_PEER) --out docs/work-precision/bullet.md; \
	else $(NO_BULLET_PEER); fi
	$(BUILD)/bench/a3-targets --out docs/work-precision/targets.md \
	  $$([ -x $(BULLET_PEER) ] && echo --bullet docs/work-precision/bullet.md)
	$(BUILD)/bench/a3-micro-self-collision --benchmark_repetitions=3 \
	  --benchmark_report_aggregates_only=true --benchmark_color=false \
	  --benchmark_out=docs/work-precision/self-collision.txt --benchmark_out_format=console
	$(BUILD)/bench/a3-cloth-models --out docs/work-precision/cloth-models.md
	$(BUILD)/bench/a3-cloth-convergence --out docs/work-precision/cloth-convergence.md
	$(BUILD)/bench/a3-xpbd-at-scale --out docs/work-precision/xpbd-at-scale.md

# A coarse sweep (about a minute) that checks the tool works; no timing is asserted.
bench-quick: deps
	$(MAKE) --no-print-directory build-all
	$(BUILD)/bench/a3-work-precision --quick --check --csv $(BUILD)/work-precision-quick.csv
	@if [ -x $(BULLET_PEER) ]; then $(BULLET_PEER) --quick; else $(NO_BULLET_PEER); fi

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

# The second compiler: clang++ builds the library and its tests (warnings as errors) and runs
# them; the window, the pictures and the benchmarks stay with g++.
CLANG_BUILD = build-clang
clang: deps
	cmake -S . -B $(CLANG_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
	  -DA3_WERROR=ON -DA3_BUILD_APPS=OFF -DA3_BUILD_BENCH=OFF
	cmake --build $(CLANG_BUILD) -j $(JOBS)
	cd $(CLANG_BUILD) && ctest --output-on-failure -j $(JOBS)

# Every C++ file as .clang-format wants it (format: rewrite them so).
FORMATTED = $(shell git ls-files '*.cpp' '*.h' 2>/dev/null)
format-check:
	clang-format --dry-run -Werror $(FORMATTED)
format:
	clang-format -i $(FORMATTED)

# a3::core alone, as a library user builds it: only Eigen and nlohmann-json may be found.
CORE_BUILD = build-core
core-only:
	cmake -S . -B $(CORE_BUILD) -DA3_BUILD_APPS=OFF -DA3_BUILD_TESTS=OFF -DA3_BUILD_BENCH=OFF \
	  -DCMAKE_DISABLE_FIND_PACKAGE_GLUT=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenGL=ON \
	  -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON \
	  -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON \
	  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON
	cmake --build $(CORE_BUILD) -j $(JOBS)

# Debug (assertions on, Eigen's bounds checks included) at -O1, as the sanitizers' manuals
# advise: at -O0 Eigen's expression templates are not inlined and the suite runs several
# times slower, with nothing more found.
sanitize: deps
	cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
	  -DA3_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(ASAN) -j $(JOBS)
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

# ThreadSanitizer on the concurrency tests alone (several threads evaluating one system at
# once, and loops split over the worker threads): the library and that one test executable,
# with clang++.
TSAN_BUILD = build-tsan
tsan: deps
	cmake -S . -B $(TSAN_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DA3_TSAN=ON -DA3_WERROR=ON -DA3_BUILD_APPS=OFF -DA3_BUILD_BENCH=OFF
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target a3_concurrency_tests
	cd $(TSAN_BUILD) && ctest --output-on-failure -L concurrency

# The largest stable step of every solver on the default and the stiff cloth (a few minutes;
# $(BUILD)/bench/stability_limits --triangles-only measures the triangle cloth's scenes, an hour
# or more).
stability: deps
	$(MAKE) --no-print-directory build-all
	$(BUILD)/bench/stability_limits

clean:
	rm -rf $(BUILD) $(ASAN) $(CLANG_BUILD) $(CORE_BUILD) $(FUZZ_BUILD) $(TSAN_BUILD) a3 a3-headless $(FRAMES)

# Rewrites the shipped scene files from the built-in scenes.
scenes: build
	for f in scenes/*.json; do n=$$(basename $$f .json); ./a3-headless r --system $$n --print-scene > $$f; done

# --- fuzzing the scene parser (clang's libFuzzer) ---
FUZZ_SECONDS ?= 60
FUZZ_BUILD = build-fuzz
FUZZ_BIN = $(FUZZ_BUILD)/scene_fuzzer

# The fuzzer is a CMake target of its own build (clang, the library's sources and flags).
fuzz-build:
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DA3_BUILD_FUZZER=ON -DA3_BUILD_APPS=OFF -DA3_BUILD_TESTS=OFF -DA3_BUILD_BENCH=OFF \
	  $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target scene_fuzzer

# Seeds too large to keep in the repository, made here: 80,000 levels of nesting, a file over
# the 1 MiB size limit, a name holding a bracketed list of 20,000 numbers.
FUZZ_SEEDS = $(BUILD)/fuzz-seeds
fuzz-seeds:
	@mkdir -p $(FUZZ_SEEDS)
	@head -c 80000 /dev/zero | tr '\0' '[' > $(FUZZ_SEEDS)/deep-80000.json
	@{ printf '{"name": "'; head -c 1100000 /dev/zero | tr '\0' 'a'; \
	   printf '", "system": {"type": "cloth"}}'; } > $(FUZZ_SEEDS)/over-size-limit.json
	@{ printf '{"name": "['; seq -s, 0 19999 | tr -d '\n'; \
	   printf ']", "system": {"type": "cloth"}}'; } > $(FUZZ_SEEDS)/long-bracketed-name.json

# Every kept regression input and made seed once (whole, as files), then a bounded run from the
# shipped scenes and those seeds (cut to -max_len).
fuzz: fuzz-build fuzz-seeds
	@mkdir -p $(BUILD)/fuzz-corpus
	@cp scenes/*.json $(BUILD)/fuzz-corpus/
	$(FUZZ_BIN) tests/fuzz/regressions/* $(FUZZ_SEEDS)/*
	$(FUZZ_BIN) -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -timeout=10 \
	  -artifact_prefix=$(BUILD)/ $(BUILD)/fuzz-corpus tests/fuzz/regressions $(FUZZ_SEEDS)
