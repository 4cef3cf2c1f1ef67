# Front door. `make demo` sets everything up and runs the main job; `make test` runs the
# whole suite. Both install missing Debian packages first (scripts/install-deps.sh).
JOBS ?= $(shell nproc)

.PHONY: all deps demo test test-release test-debug test-clang format clean
# keep the configured build trees between runs
.PRECIOUS: build/%/build.ninja

all: demo

deps:
	@scripts/install-deps.sh

build/%/build.ninja: CMakeLists.txt CMakePresets.json
	cmake --preset $* >/dev/null

build-%: deps build/%/build.ninja
	cmake --build --preset $* -j $(JOBS)

demo: build-release
	./build/release/cli/topofuzz demo

test-release: build-release
	ctest --preset release -j $(JOBS)

test-debug: build-debug
	ctest --preset debug -j $(JOBS)

test-clang: build-clang
	ctest --preset clang -j $(JOBS)

# The whole suite: g++ release, g++ with ASan + UBSan, clang 14; every build with -Werror.
test: test-release test-debug test-clang

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build
