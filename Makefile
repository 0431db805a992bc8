# One entry point for the developer's tools. `make help` lists the targets.
# `make run` and `make test` install what is missing themselves (Debian packages, a venv).
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
JOBS ?= $(shell nproc)
BUILD ?= build/cmake-release
ASAN_BUILD ?= build/cmake-asan
EXTRAS ?= test

.PHONY: help deps venv install build test test-cpp test-py test-asan run bench dev-tools format lint stubs clean

help:
	@echo "make run        the main job (installs what is missing first)"
	@echo "make test       every test: ctest, pytest, and the C++ tests under ASan+UBSan"
	@echo "make bench      the benchmarks in tools/bench (figures for the README)"
	@echo "make format     clang-format + ruff format;  make lint: ruff + clang-format --dry-run"

deps:
	@bash tools/install-deps.sh

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip

venv: deps $(PY)

# Non-editable install; scikit-build-core keeps its build tree in build/python-* between runs.
install: venv
	$(PY) -m pip install -q ".[$(EXTRAS)]"

build: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

test-cpp: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGTSOM_NAV_SANITIZE=ON -DGTSOM_NAV_BUILD_BENCH=OFF
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

test-py: install
	$(PY) -m pytest

test: test-cpp test-py test-asan

# The paper's experiment: cross maze, 150 episodes, into runs/<date-time>/ (figures included).
run: install
	$(VENV)/bin/gtsom-nav run

bench: build install
	$(BUILD)/tools/bench/bench_gtsom
	$(BUILD)/tools/bench/bench_agent
	$(BUILD)/tools/bench/bench_mapper
	$(PY) tools/bench/bench_gtsom.py
	$(BUILD)/tools/bench/bench_world
	$(PY) tools/bench/bench_world.py
	$(PY) tools/bench/bench_sweep.py

dev-tools: venv
	$(PY) -m pip install -q ruff clang-format pybind11-stubgen

format: dev-tools
	$(VENV)/bin/clang-format -i $$(git ls-files '*.cpp' '*.hpp')
	$(VENV)/bin/ruff format python tests tools

lint: dev-tools
	$(VENV)/bin/clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')
	$(VENV)/bin/ruff check python tests tools

# Regenerate the type stubs of gtsom_nav._core from the built module (a test checks they match).
stubs: install dev-tools
	$(VENV)/bin/pybind11-stubgen gtsom_nav._core -o build/stubs --numpy-array-use-type-var \
	  --ignore-invalid-expressions ".*"
	cp build/stubs/gtsom_nav/_core.pyi python/gtsom_nav/_core.pyi

clean:
	rm -rf build $(VENV)
