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

.PHONY: help deps venv install build test test-cpp test-py test-asan run bench format lint clean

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

run: install
	$(VENV)/bin/gtsom-nav demo

bench: build install
	$(BUILD)/tools/bench/bench_gtsom
	$(BUILD)/tools/bench/bench_mapper
	$(PY) tools/bench/bench_gtsom.py
	$(BUILD)/tools/bench/bench_world
	$(PY) tools/bench/bench_world.py

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')
	$(VENV)/bin/ruff format python tests tools

lint:
	clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')
	$(VENV)/bin/ruff check python tests tools
	$(VENV)/bin/ruff format --check python tests tools

clean:
	rm -rf build $(VENV)
