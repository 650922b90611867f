# Thin wrapper around CMake and the suite. The two commands a new user needs:
#   make gallery   render every variant of every demo on osmesa and egl, compare with the goldens,
#                  write out/gallery/ (index.html, report.json, exercises.html), print the failures and counts
#   make test      the same set-up, then ctest (labels unit, cli, golden, window)
BUILD ?= build
JOBS ?= $(shell nproc)
SUITE = $(BUILD)/bin/cglab_suite --bin $(BUILD)/bin --demos $(BUILD)/demos.txt --golden golden

.PHONY: all deps configure build test gallery golden bench bench-suite exercises format clean

all: build

deps:
	@sh cmake/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

gallery: build
	$(SUITE) --out out/gallery gallery --backends osmesa,egl --exercises docs/exercises.md

# Rewrites only missing or failing goldens from osmesa renders; review with git diff. Never in CI.
golden: build
	$(SUITE) --out out/golden golden

# `make bench DEMO=name` benches one demo (no process-cost rows); SIZE=WxH another frame size.
bench: build
	$(SUITE) --out out/bench bench --bare-osmesa $(BUILD)/bin/bare_osmesa --plots tools/plots $(if $(DEMO),--only $(DEMO)) $(if $(SIZE),--size $(SIZE))

# docs/exercises.md from docs/exercises.md.in, the numbers from the demos' --json (commit the page).
exercises: build
	$(SUITE) --out out/exercises exercises --template docs/exercises.md.in --page docs/exercises.md

# The golden suite's wall time before and after --batch, against one bare OSMesa process per render
# (docs/benchmarks.md).
bench-suite: build
	sh tools/time_golden_suite.sh $(BUILD) 2

format:
	git ls-files -z '*.cpp' '*.h' '*.c' | xargs -0 clang-format -i

clean:
	rm -rf $(BUILD) out
