# Front door. `make demo` sets everything up and runs the main job; `make test` runs the
# whole suite. Both install missing Debian packages first (scripts/install-deps.sh).
JOBS ?= $(shell nproc)

.PHONY: all deps demo report throughput steady coverage test test-release test-debug test-clang fuzz-build fuzz-smoke fuzz-smoke-cfl fuzz-cfl fuzz-afl mutants-quick mutants-source mutants-source-sample diff-quick native native-quick native-robustness builders builders-quick remesh-diff remesh-diff-quick scheme-pictures exhaust exhaust-quick findings format clean
# keep the configured build trees between runs
.PRECIOUS: build/%/build.ninja

all: demo

deps:
	@scripts/install-deps.sh

build/%/build.ninja: CMakeLists.txt CMakePresets.json
	cmake --preset $* >/dev/null

build-%: deps build/%/build.ninja
	cmake --build --preset $* -j $(JOBS)

# The main job (scripts/demo.sh): builds only the command line, then the book's known
# answers and random sequences through every oracle, a 20 s fuzzing campaign over every face
# policy, a short differential campaign against CGAL and OpenMesh, and the mutants' quick
# mode; a header per stage and one verdict line. Everything it writes is under build/.
demo: deps
	scripts/demo.sh

# A short differential campaign, deterministic (seed 1, an operator budget): fails only on a
# finding whose signature is not in the committed report (a new library bug or a regression).
diff-quick: build-release
	./build/release/cli/topofuzz diff --against all --seed 1 --operators 20000 \
	  --baseline reports/findings/index.json --out build/findings

# Bounded-exhaustive verification (docs/exhaust.md): every map with at most 5 edges, every
# operator instance on each under every face policy; every map with at most 4 edges against
# every library, with the committed findings as the baseline. `make exhaust` writes the
# committed report (reports/exhaust/, N = 1 … 6).
exhaust-quick: build-release
	mkdir -p build/reports/exhaust
	./build/release/cli/topofuzz exhaust --max-edges 5 --json build/reports/exhaust/reference.json
	./build/release/cli/topofuzz exhaust --max-edges 4 --against all \
	  --baseline reports/findings/index.json --out build/reports/exhaust/findings \
	  --json build/reports/exhaust/against.json

exhaust: build-release
	mkdir -p reports/exhaust
	for n in 1 2 3 4 5 6; do \
	  ./build/release/cli/topofuzz exhaust --max-edges $$n --jobs 2 --json reports/exhaust/reference-$$n.json \
	    > reports/exhaust/reference-$$n.txt || exit 1; done
	./build/release/cli/topofuzz exhaust --max-edges 4 --against all --out reports/exhaust/findings \
	  --baseline reports/findings/index.json --json reports/exhaust/against-4.json \
	  > reports/exhaust/against-4.txt
	./build/release/cli/topofuzz exhaust --max-edges 4 --against all --workarounds \
	  --baseline reports/findings/index.json --out reports/exhaust/findings-workarounds \
	  --json reports/exhaust/against-4-workarounds.json > reports/exhaust/against-4-workarounds.txt

# The libraries' own composite operators against the catalog (topofuzz native): a quick
# deterministic run in `make test`, and the committed report (reports/native/, 10 minutes per
# adapter) with `make native`.
native-quick: build-release
	./build/release/cli/topofuzz native --against all --seed 1 --sequences 2000 \
	  --baseline reports/native/index.json --out build/native

native: build-release
	@# exit code 1 means "findings written", which is this target's purpose; 2 or more fails
	./build/release/cli/topofuzz native --against all --seed 1 --seconds 600 --out reports/native \
	  || test $$? -eq 1

# Builders and readers under test (topofuzz builders, docs/builders.md): a quick deterministic
# run in `make test` against the committed report's findings, and the committed report
# (reports/builders/) with `make builders`.
builders-quick: build-release
	./build/release/cli/topofuzz builders --against all --seed 1 --soups 400 \
	  --baseline reports/builders/index.json --out build/builders --work build/builders-work

# Line and branch coverage of kernel/ and oracles/ (gcovr; reports/coverage/): the coverage
# preset's ctest suite, counters zeroed first.
coverage: deps build/coverage/build.ninja
	cmake --build --preset coverage -j2
	find build/coverage -name '*.gcda' -delete
	ctest --preset coverage -j2
	python3 reports/tools/coverage.py . build/coverage reports/coverage

# The campaign's throughput, before and after the shared lockstep, at K = 1, 8, 32 and
# unchecked, in one run (reports/throughput/).
throughput: build-release
	python3 reports/tools/throughput.py ./build/release/cli/topofuzz reports/throughput --seconds 10 --repeat 3

# Steady state (issue 17): the churn benchmark (10^7 pairs on a 10^5-face torus, every policy
# with and without compaction, CGAL, OpenMesh) and, with 5 repetitions, workloads 1 to 3 at
# s <= 8, the implicit sweeps, the triangle and quad tori, the balanced policy and the peers at
# s = 2^20 and the validators (every goal of the report's summary), into reports/bench/churn.json
# and steady.json (each written under build/ first, then moved into place); `make report` shows
# them.
STEADY_FILTER = ^(split_merge|handle)/[a-z]+/(4|8)/|^(split_merge|handle)/implicit/|^small_faces/|^(split_merge|handle)/(balanced|cgal|openmesh)/1048576/|^validate/
steady: build-release
	./build/release/bench/topofuzz_bench_churn > build/churn.json.part
	./build/release/bench/topofuzz_bench_faces --benchmark_filter='$(STEADY_FILTER)' \
	  --benchmark_repetitions=5 --benchmark_format=json > build/steady.json.part
	mv build/churn.json.part reports/bench/churn.json
	mv build/steady.json.part reports/bench/steady.json

builders: build-release
	@# exit code 1 means "findings written", which is this target's purpose; 2 or more fails
	./build/release/cli/topofuzz builders --against all --seed 1 --seconds 120 \
	  --out reports/builders --work build/builders-work || test $$? -eq 1

# The schemes against the libraries' subdivision (docs/schemes.md, "The libraries"): every
# closed mesh of the CGAL data set up to 200,000 faces, the known meshes and 200 random
# polygon meshes; the committed report is reports/schemes/. remesh-diff-quick (in `make test`)
# runs the known and 40 random meshes.
remesh-diff: build-release
	mkdir -p build/cgal-data reports/schemes
	tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C build/cgal-data data/meshes
	./build/release/cli/topofuzz remesh-diff --known --random 200 --quiet \
	  $$(ls build/cgal-data/data/meshes/*.off build/cgal-data/data/meshes/*.obj build/cgal-data/data/meshes/*.ply 2>/dev/null) \
	  --json build/remesh-diff.jsonl.part --report build/remesh-diff.md.part
	mv build/remesh-diff.jsonl.part reports/schemes/differential.jsonl
	mv build/remesh-diff.md.part reports/schemes/differential.md

# The meshes behind the report's scheme pictures (reports/schemes/pictures/): the cube and a
# torus before and after one level of each scheme, by `topofuzz remesh`; `make report` draws them.
scheme-pictures: build-release
	python3 reports/tools/scheme_pictures.py build/release/cli/topofuzz reports/schemes/pictures

remesh-diff-quick: build-release
	./build/release/cli/topofuzz remesh-diff --known --random 40 --quiet --report build/remesh-diff-quick.md

# Robustness mode (docs/native-operators.md): instances outside each library's documented
# domain; the committed report is reports/native/robustness/.
native-robustness: build-release
	@# exit code 1 means "findings written", which is this target's purpose; 2 or more fails
	./build/release/cli/topofuzz native --against all --seed 1 --robustness --seconds 120 \
	  --timeout 3 --out reports/native/robustness || test $$? -eq 1

# The committed findings report (reports/findings/): a longer campaign. Only this target
# (and `make report`) writes into the tracked reports/; every default output is under build/.
findings: build-release
	@# exit code 1 means "findings written", which is this target's purpose; 2 or more fails
	./build/release/cli/topofuzz diff --against all --seed 1 --seconds 120 --out reports/findings \
	  || test $$? -eq 1

# The committed report (reports/index.html, summary.md, plots/) from the committed data:
# run `./build/release/cli/topofuzz bench --full --out reports/bench` first to refresh it.
report: build-release
	./build/release/cli/topofuzz report --in reports --out reports

# ctest through scripts/ctest-no-skips.sh: a test that is skipped or does not run fails.
test-release: build-release
	scripts/ctest-no-skips.sh release -j $(JOBS)

test-debug: build-debug
	scripts/ctest-no-skips.sh debug -j $(JOBS)

test-clang: build-clang
	scripts/ctest-no-skips.sh clang -j $(JOBS)

# The libFuzzer targets, built by the OSS-Fuzz build script with OSS-Fuzz's own variables
# (ASan + UBSan, -fsanitize=fuzzer-no-link; $LIB_FUZZING_ENGINE = -fsanitize=fuzzer).
OSS_FLAGS = -O1 -fno-omit-frame-pointer -gline-tables-only -fsanitize=address,undefined \
  -fno-sanitize-recover=undefined -fsanitize-address-use-after-scope -fsanitize=fuzzer-no-link
fuzz-build: deps
	CC=clang CXX=clang++ CFLAGS="$(OSS_FLAGS)" CXXFLAGS="$(OSS_FLAGS)" \
	  LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=$(CURDIR)/build/oss-fuzz-out fuzz/oss-fuzz-build.sh

# Every fuzz target, seed 1, a fixed number of runs (at most FUZZ_SECONDS each) on its seeds
# and regressions; a finding fails.
FUZZ_SECONDS ?= 60
fuzz-smoke: fuzz-build
	TOPOFUZZ_FUZZ_BIN=build/oss-fuzz-out fuzz/run-smoke.sh $(FUZZ_SECONDS)

# .clusterfuzzlite/build.sh as the OSS-Fuzz image runs it: a fresh copy without build/, the
# image's environment and packages only; every target it builds must run its seeds.
fuzz-cfl: deps
	fuzz/test-clusterfuzzlite.sh

# The same harnesses under AFL++ (afl-clang-fast++ with -fsanitize=fuzzer).
fuzz-afl: deps
	CC=afl-clang-fast CXX=afl-clang-fast++ CFLAGS="-O1 -g" CXXFLAGS="-O1 -g" \
	  LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=$(CURDIR)/build/afl-out \
	  TOPOFUZZ_OSS_BUILD_DIR=$(CURDIR)/build/afl fuzz/oss-fuzz-build.sh

# Every named kernel mutant against the properties and a 1-second campaign; a survivor fails.
mutants-quick: build-mutants
	./build/mutants/cli/topofuzz mutants --quick --out build/mutants-report
	@# an id that does not exist is a usage error, not "0 of 0 killed"
	@./build/mutants/cli/topofuzz mutants --only 99 --out build/mutants-report; test $$? -eq 2

# Source-level mutants (topofuzz mutants --source): the committed report under
# reports/source-mutants/, resumable (results.jsonl). MUTANTS_SAMPLE=0 runs all of them (days
# on 2 cores); the committed run is MUTANTS_SAMPLE=200.
MUTANTS_SAMPLE ?= 0
MUTANTS_JOBS ?= 1
mutants-source: build-release
	./build/release/cli/topofuzz mutants --source --sample $(MUTANTS_SAMPLE) --seed 1 \
	  --jobs $(MUTANTS_JOBS) --equivalent reports/source-mutants/equivalent.json --out reports

# CI's sample: a few source mutants of kernel/, oracles/ and formats/ (no adapters, so the
# scratch build is short), chosen by seed; any survivor fails.
mutants-source-sample: build-release
	CXX=$${CXX:-$$(command -v clang++ || echo c++)} ./build/release/cli/topofuzz mutants --source --folders kernel,oracles,formats --sample 4 \
	  --seed 1 --min-score 1 --ctest '' --equivalent reports/source-mutants/equivalent.json \
	  --work build/source-mutants-ci --out build/reports

# The whole suite: g++ release, g++ with ASan + UBSan, clang 14 (every build with -Werror),
# every libFuzzer target for a bounded time, a bounded campaign, the mutants' quick mode and
# a sample of source-level mutants.
# The debug preset is clang++ with ASan + UBSan: it is also the warning-free clang build
# (test-clang, a plain clang++ build, is for local use). Under the sanitizers ctest leaves
# out the tests whose work the release stage already does at full scale (CMakePresets.json,
# the debug test preset's filter): the 100k-operator sequences, three campaign-isolation tests
# that shrink through many hangs or crashes, the exhaustive composite sweeps, the exhaustive
# differential at 3 edges (exhaust-quick runs it at 4), the rule mutants, the real CGAL meshes
# and the report checks.
# The fuzzers' smoke run in CI takes the targets that fuzz-cfl built with OSS-Fuzz's own
# build script (the six parser and operator targets; diff_fuzzer and cli_fuzzer need the
# adapters, which that image lacks: their corpora are replayed by ctest under ASan, and
# `make fuzz-smoke` runs all eight).
fuzz-smoke-cfl: fuzz-cfl
	TOPOFUZZ_FUZZ_BIN=build/cfl-test/out fuzz/run-smoke.sh $(FUZZ_SECONDS)

test: test-release test-debug fuzz-smoke-cfl mutants-quick mutants-source-sample diff-quick native-quick builders-quick remesh-diff-quick exhaust-quick
	./build/release/cli/topofuzz fuzz --seconds 20 --check-every 1 --out build/fuzz-findings

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build
