# Polyp — quick start on Debian 12 (as root or with sudo):
#   make run    install what is missing, build, open the app on the demo anemone
#   make test   install what is missing, build, run every test (what CI runs)
.PHONY: run test deps build bench format format-check clean

PRESET ?= dev
BUILD = build/$(PRESET)
JOBS ?= $(shell nproc)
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
	xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset ci -j $(JOBS)
	cmake --preset asan
	cmake --build build/asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset asan -j $(JOBS)

bench: PRESET := ci
bench: build
	$(BUILD)/bench/polyp-bench

format:
	git ls-files --cached --others --exclude-standard '*.cpp' '*.h' | xargs clang-format -i

format-check:
	@git ls-files --cached --others --exclude-standard '*.cpp' '*.h' | xargs clang-format --dry-run -Werror

clean:
	rm -rf build
