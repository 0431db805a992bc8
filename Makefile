# One entry point for the developer's tools. `make help` lists the targets.
# `make run` and `make test` install what is missing themselves (Debian packages, a venv).
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
JOBS ?= $(shell nproc)
BUILD ?= build/cmake-release
ASAN_BUILD ?= build/cmake-asan
TSAN_BUILD ?= build/cmake-tsan
EXTRAS ?= test,ros2
# Warnings are errors under CI (CI=true) and wherever WERROR=ON is given.
WERROR ?= $(if $(CI),ON,OFF)

.PHONY: help deps venv install build test test-cpp test-py test-asan test-tsan fuzz run bench dev-tools format lint typecheck stubs stubs-check clean

help:
	@echo "make run          the paper's experiment (installs the runtime when missing; ARGS=... to gtsom-nav run)"
	@echo "make test         everything CI runs: lint, typecheck, stubs-check, test-cpp, test-py, test-asan, test-tsan"
	@echo "make deps         the Debian packages (tools/install-deps.sh)"
	@echo "make install      the package into ./.venv (non-editable, with the [test] and [ros2] extras, for make test)"
	@echo "make build        the C++ core, tests and benchmarks (CMake, Release) in $(BUILD)"
	@echo "make test-cpp     ctest on the Release build"
	@echo "make test-py      pytest on the installed package"
	@echo "make test-asan    ctest under AddressSanitizer + UndefinedBehaviorSanitizer"
	@echo "make test-tsan    the C++ thread tests (WorldBatch's workers) under ThreadSanitizer"
	@echo "make fuzz         the parsers' fuzz tests with the long hypothesis profile (minutes)"
	@echo "make lint         ruff check, ruff format --check, clang-format --dry-run"
	@echo "make typecheck    mypy on the package ([tool.mypy] in pyproject.toml)"
	@echo "make stubs        regenerate python/gtsom_nav/_core.pyi from the built module"
	@echo "make stubs-check  regenerate the stubs elsewhere and fail on any difference"
	@echo "make format       clang-format -i and ruff format"
	@echo "make bench        the benchmarks in tools/bench (figures for the README)"
	@echo "make dev-tools    the pinned developer tools (tools/dev-requirements.txt)"
	@echo "make clean        remove build/ and .venv/"

deps:
	@bash tools/install-deps.sh

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip

venv: deps $(PY)

# Non-editable install; scikit-build-core keeps its build tree in build/python-* between runs.
# With the test extra, also the test-only module gtsom_nav._test_hooks (tests/python/native/).
install: venv
	$(PY) -m pip install -q ".[$(EXTRAS)]" $(if $(findstring test,$(EXTRAS)),-C cmake.define.GTSOM_NAV_BUILD_TEST_HOOKS=ON)
	@touch $(RUN_STAMP)

# `make run` installs the runtime alone (no test extra: no torch, ray, mypy, hypothesis), and
# only when a tracked source is newer than its stamp: a second `make run` goes straight to the
# run. `make install` (the test extra) satisfies it too.
RUN_STAMP := $(VENV)/.gtsom-nav-runtime
RUN_SOURCES := $(shell git ls-files CMakeLists.txt pyproject.toml README.md cpp bindings python 2>/dev/null)

$(RUN_STAMP): $(RUN_SOURCES) | venv
	$(PY) -m pip install -q .
	@touch $@

build: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DGTSOM_NAV_WERROR=$(WERROR)
	cmake --build $(BUILD) -j $(JOBS)

test-cpp: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGTSOM_NAV_SANITIZE=ON -DGTSOM_NAV_BUILD_BENCH=OFF \
	  -DGTSOM_NAV_WERROR=$(WERROR)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

# ThreadSanitizer over the C++ code that runs threads: WorldBatch's worker pool (its tests,
# the WorldBatch.* cases of gtsom_nav_tests). The flags go in through CMAKE_*_FLAGS (TSan
# cannot be combined with GTSOM_NAV_SANITIZE's ASan); only that test executable is built.
# MRPT, Box2D and the C++ runtime are not instrumented: the cases run touch no MRPT code.
TSAN_FLAGS := -fsanitize=thread -fno-omit-frame-pointer -g
test-tsan: deps
	cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGTSOM_NAV_BUILD_BENCH=OFF \
	  -DGTSOM_NAV_BUILD_PYTHON=OFF -DGTSOM_NAV_WERROR=$(WERROR) -DCMAKE_CXX_FLAGS="$(TSAN_FLAGS)" \
	  -DCMAKE_C_FLAGS="$(TSAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
	  -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target gtsom_nav_tests
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --test-dir $(TSAN_BUILD) --output-on-failure -j $(JOBS) -R 'WorldBatch'

test-py: install
	$(PY) -m pytest

# The fuzz tests (tests/python/test_fuzz_*.py) with HYPOTHESIS_PROFILE=fuzz: many more examples
# than CI's default profile (tests/python/conftest.py). A crash kills pytest: faulthandler prints
# the test, and hypothesis's database (.hypothesis/) replays the failing input on the next run.
fuzz: install
	HYPOTHESIS_PROFILE=fuzz $(PY) -m pytest -q tests/python/test_fuzz_*.py tests/python/test_config_fuzz.py

test: lint typecheck stubs-check test-cpp test-py test-asan test-tsan

# The paper's experiment: cross maze, 150 episodes, into runs/<date-time>/ (figures included).
# ARGS go to `gtsom-nav run`: make run ARGS="--maze t_maze --episodes 50".
run: deps $(RUN_STAMP)
	$(VENV)/bin/gtsom-nav run $(ARGS)

bench: build install
	$(BUILD)/tools/bench/bench_gtsom
	$(BUILD)/tools/bench/bench_agent
	$(BUILD)/tools/bench/bench_mapper
	$(BUILD)/tools/bench/bench_replay_mrpt
	$(PY) tools/bench/bench_gtsom.py
	$(BUILD)/tools/bench/bench_world
	$(PY) tools/bench/bench_world.py
	$(PY) tools/bench/bench_sweep.py

dev-tools: venv
	$(PY) -m pip install -q -r tools/dev-requirements.txt

format: dev-tools
	$(VENV)/bin/clang-format -i $$(git ls-files '*.cpp' '*.hpp')
	$(VENV)/bin/ruff format python studies tests tools

lint: dev-tools
	$(VENV)/bin/clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')
	$(VENV)/bin/ruff check python studies tests tools
	$(VENV)/bin/ruff format --check python studies tests tools

typecheck: install dev-tools
	$(VENV)/bin/mypy

# Regenerate the type stubs of gtsom_nav._core from the built module (a test checks they match).
STUBGEN = $(VENV)/bin/pybind11-stubgen gtsom_nav._core -o build/stubs --numpy-array-use-type-var \
	  --ignore-invalid-expressions ".*"

stubs: install dev-tools
	$(STUBGEN)
	cp build/stubs/gtsom_nav/_core.pyi python/gtsom_nav/_core.pyi

stubs-check: install dev-tools
	$(STUBGEN)
	@diff -u python/gtsom_nav/_core.pyi build/stubs/gtsom_nav/_core.pyi \
	  || { echo "python/gtsom_nav/_core.pyi is stale: run 'make stubs' and commit it"; exit 1; }

clean:
	rm -rf build $(VENV)
