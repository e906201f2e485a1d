# Polyp — quick start on Debian 12 (as root or with sudo):
#   make run    install what is missing, build, open the app on the demo anemone
#   make test   install what is missing, build, run every test (what CI runs)
.PHONY: run test deps build bench fuzz format format-check clean

PRESET ?= dev
BUILD = build/$(PRESET)
JOBS ?= $(shell nproc)
# Tests run with address-space randomization off: CGAL's mean curvature flow orders its edge
# collapses by address, so a rig's details can differ between runs (docs/rigging.md).
NORANDOM := setarch $(shell uname -m) -R
# GL needs an X server: use the real display when there is one, Xvfb otherwise.
XRUN := $(if $(DISPLAY),,xvfb-run -a -s "-screen 0 1600x1000x24")

deps:
	@bash cmake/install-deps.sh
	@bash cmake/install-validator.sh

build: deps
	cmake --preset $(PRESET)
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(XRUN) $(BUILD)/app/polyp

# CI: formatting, the warnings-as-errors build and all tests, then the sanitizer pass.
test: PRESET := ci
test: deps format-check
	cmake --preset ci
	cmake --build build/ci -j $(JOBS)
	$(NORANDOM) xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset ci -j $(JOBS)
	cmake --preset asan
	cmake --build build/asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  $(NORANDOM) xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset asan -j $(JOBS)
	$(MAKE) fuzz

# libFuzzer (clang, ASan + UBSan) on the file readers, FUZZ_SECONDS each: a crash fails the run
# and leaves the input in build/fuzz/ (crash-…); run `make fuzz FUZZ_SECONDS=600` for longer.
FUZZ_SECONDS ?= 40
FUZZ = build/fuzz/tests/fuzz
FUZZ_FLAGS = -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=4096 -timeout=60 -print_final_stats=1
fuzz: deps
	cmake --preset fuzz
	cmake --build build/fuzz -j $(JOBS)
	mkdir -p build/fuzz/corpus/project build/fuzz/corpus/stroke build/fuzz/corpus/mesh
	cd build/fuzz && tests/fuzz/fuzz_project $(FUZZ_FLAGS) corpus/project ../../tests/fixtures
	cd build/fuzz && tests/fuzz/fuzz_stroke $(FUZZ_FLAGS) corpus/stroke ../../data/strokes ../../tests/fuzz/seeds/stroke
	cd build/fuzz && tests/fuzz/fuzz_mesh $(FUZZ_FLAGS) corpus/mesh ../../tests/fuzz/seeds/mesh

bench: PRESET := ci
bench: build
	$(BUILD)/bench/polyp-bench

format:
	git ls-files --cached --others --exclude-standard '*.cpp' '*.h' | xargs clang-format -i

format-check:
	@git ls-files --cached --others --exclude-standard '*.cpp' '*.h' | xargs clang-format --dry-run -Werror

clean:
	rm -rf build
