# Thin wrapper around CMake and the suite. The two commands a new user needs:
#   make gallery   render every variant of every demo on osmesa and egl, compare with the goldens,
#                  write out/gallery/ (index.html, report.json, exercises.html), print the failures and counts
#   make test      the same set-up, then ctest (labels unit, cli, golden, window)
#   make test-sanitize   the labels unit, cli and golden built with ASan + UBSan (build-sanitize/)
BUILD ?= build
JOBS ?= $(shell nproc)
SUITE = $(BUILD)/bin/cglab_suite --bin $(BUILD)/bin --demos $(BUILD)/demos.txt --golden golden

.PHONY: all deps configure build test test-sanitize gallery golden bench bench-suite exercises format clean

all: build

deps:
	@sh cmake/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The labels unit, cli and golden with AddressSanitizer (leaks too) and UndefinedBehaviorSanitizer
# (also float-cast-overflow) in their own build folder; every finding aborts its process, so a test
# fails. -O1 -g1 and only the targets these labels run keep the build cheap. The demos the golden
# and cli tests start are the sanitized ones in $(SANITIZE_BUILD)/bin. Leaks inside Mesa's own
# (uninstrumented) libraries are suppressed in tools/sanitize/lsan.supp, each line with its reason.
SANITIZE_BUILD ?= build-sanitize
SANITIZE = -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer
SANITIZE_REPORT = halt_on_error=1:abort_on_error=1:print_stacktrace=1
# intercept_tls_get_addr=0: GCC 12's LSan guesses the layout of a dlopen'd library's thread-local
# block from its address and sometimes reads a bogus range (google/sanitizers#1322); its tracer then
# crashes ('Tracer caught signal 11' after 'DTLS 18 at 0x000000000942-0x000800001a44' in every run of
# optics --variant reflection --compare golden/optics/reflection.png).
SANITIZE_ENV = UBSAN_OPTIONS=$(SANITIZE_REPORT) \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tools/sanitize/lsan.supp:print_suppressions=0 \
  ASAN_OPTIONS=$(SANITIZE_REPORT):intercept_tls_get_addr=0
# Without the leak check (ASan and UBSan still on): with GALLIUM_DRIVER=bogus Mesa's EGL loader
# unloads swrast_dri.so after the failed screen, so its leaks have no library name to suppress.
SANITIZE_NO_LEAK_CHECK = BackendLibraries.AnUnknownGalliumDriverIsOneLineNotACrash
test-sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DCMAKE_C_FLAGS="$(SANITIZE)" -DCMAKE_CXX_FLAGS="$(SANITIZE)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE)" \
	  -DCMAKE_SHARED_LINKER_FLAGS="$(SANITIZE)" -DCMAKE_MODULE_LINKER_FLAGS="$(SANITIZE)" >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target unit_cli_golden_tests
	$(SANITIZE_ENV):detect_leaks=1 ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS) \
	  -L 'unit|cli|golden' -E '$(SANITIZE_NO_LEAK_CHECK)'
	$(SANITIZE_ENV):detect_leaks=0 ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -R '$(SANITIZE_NO_LEAK_CHECK)'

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
