# Polyp — quick start on Debian 12 (as root or with sudo):
#   make run    install what is missing, build, open the app on the demo anemone
#   make test   install what is missing, build, run every test (what CI runs)
.PHONY: run test deps build bench fuzz fuzz-build fuzz-explore format format-check clean

PRESET ?= dev
BUILD = build/$(PRESET)
JOBS ?= $(shell nproc)
# A failed test is run once more (--repeat until-pass:2), and the log shows it: a guard kept while
# the fixes of the two flakes found so far settle (rig_job_tests' crash when the job finished inside
# the progress dialog's own event processing; CGAL's address-ordered edge collapses).
# Tests run with address-space randomization off as a second guard for the rig's reproducibility
# (docs/rigging.md).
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
	$(NORANDOM) xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset ci -j $(JOBS) --repeat until-pass:2
	cmake --preset asan
	cmake --build build/asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  $(NORANDOM) xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset asan -j $(JOBS) --repeat until-pass:2
	$(MAKE) fuzz

# libFuzzer (clang, ASan + UBSan) on the file readers. `make fuzz` (part of `make test`) is
# deterministic: a fixed seed and FUZZ_RUNS inputs per target from the seeds alone, so what passed
# here passes in CI. `make fuzz-explore` searches for new crashes for FUZZ_SECONDS per target
# (its corpus grows in build/fuzz/corpus); a crash leaves its input in build/fuzz (crash-…) —
# add it to tests/fuzz/seeds/ with a test once fixed.
FUZZ_RUNS ?= 3000
FUZZ_SECONDS ?= 300
FUZZ_LIMITS = -rss_limit_mb=4096 -timeout=60 -print_final_stats=1
fuzz-build: deps
	cmake --preset fuzz
	cmake --build build/fuzz -j $(JOBS)
fuzz: fuzz-build
	rm -rf build/fuzz/ci && mkdir -p build/fuzz/ci/project build/fuzz/ci/stroke build/fuzz/ci/mesh
	cd build/fuzz && $(NORANDOM) tests/fuzz/fuzz_project -seed=1 -runs=$(FUZZ_RUNS) $(FUZZ_LIMITS) ci/project ../../tests/fixtures
	cd build/fuzz && $(NORANDOM) tests/fuzz/fuzz_stroke -seed=1 -runs=$$(( $(FUZZ_RUNS) * 10 )) $(FUZZ_LIMITS) ci/stroke ../../data/strokes ../../data/painted ../../data/prototype/logs ../../tests/fuzz/seeds/stroke
	cd build/fuzz && $(NORANDOM) tests/fuzz/fuzz_mesh -seed=1 -runs=$(FUZZ_RUNS) $(FUZZ_LIMITS) ci/mesh ../../tests/fuzz/seeds/mesh
	mkdir -p build/fuzz/ci/import && cp tests/fixtures/rigs/creature.fbx tests/fixtures/rigs/creature.dae build/fuzz/ci/import/
	cd build/fuzz && $(NORANDOM) tests/fuzz/fuzz_import -seed=1 -runs=$$(( $(FUZZ_RUNS) / 10 )) $(FUZZ_LIMITS) ci/import
fuzz-explore: fuzz-build
	mkdir -p build/fuzz/corpus/project build/fuzz/corpus/stroke build/fuzz/corpus/mesh
	cd build/fuzz && tests/fuzz/fuzz_project -max_total_time=$(FUZZ_SECONDS) $(FUZZ_LIMITS) corpus/project ../../tests/fixtures
	cd build/fuzz && tests/fuzz/fuzz_stroke -max_total_time=$(FUZZ_SECONDS) $(FUZZ_LIMITS) corpus/stroke ../../data/strokes ../../data/painted ../../data/prototype/logs ../../tests/fuzz/seeds/stroke
	cd build/fuzz && tests/fuzz/fuzz_mesh -max_total_time=$(FUZZ_SECONDS) $(FUZZ_LIMITS) corpus/mesh ../../tests/fuzz/seeds/mesh
	mkdir -p build/fuzz/corpus/import && cp tests/fixtures/rigs/creature.fbx tests/fixtures/rigs/creature.dae build/fuzz/corpus/import/
	cd build/fuzz && tests/fuzz/fuzz_import -max_total_time=$(FUZZ_SECONDS) $(FUZZ_LIMITS) corpus/import

format:
	git ls-files --cached --others --exclude-standard '*.cpp' '*.h' | xargs clang-format -i

format-check:
	@git ls-files --cached --others --exclude-standard '*.cpp' '*.h' | xargs clang-format --dry-run -Werror

clean:
	rm -rf build
