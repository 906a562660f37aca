# make run: build and install into .venv, then compute the mass properties of an example.
# make test: everything CI checks (format, lints, types, Rust, Python, Node and browser
# tests), at the pinned versions, with no test allowed to skip.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip --disable-pip-version-check -q
STAMP := $(VENV)/.deps-stamp
TEST_STAMP := $(VENV)/.test-deps-stamp
# every Python tool and test dependency at its exact version (tools/pins.py says how the
# file is made); the Rust toolchain is pinned by rust-toolchain.toml, npm's by
# web/package-lock.json
PINS := pins/python.txt
# the requirements of pyproject.toml's groups (one a line), installed under the pins
REQUIREMENTS = -r <(python3 tools/pins.py requirements $(1))

.PHONY: dist dist-test toolchain web web-test web-test-fast web-test-integration run test test-fast \
	test-integration test-all build lint rust-test py-test py-test-fast py-test-integration bench \
	bench-corpus \
	fuzz clean update-pins

$(STAMP): pyproject.toml $(PINS) tools/pins.py
	test -x $(PY) || python3 -m venv $(VENV)
	$(PIP) install -c $(PINS) $(call REQUIREMENTS,build lint)
	touch $(STAMP)

# the simulators that check the URDF and MJCF output and the doctor's verdicts (MuJoCo,
# PyBullet, Drake), pxr for USD stages, JAX and PyTorch for massprop.jax and massprop.torch,
# mpmath for the exact eigenproblem of the error-bound tests, the Dask, fsspec and Parquet
# of batch runs, matplotlib for pictures and Chromium for the HTML report and the page
# the check comes once every group is installed: a moved pin of a test dependency is
# installed here, after the build tools
$(TEST_STAMP): $(STAMP)
	$(PIP) install -c $(PINS) $(call REQUIREMENTS,test dist)
	$(PY) tools/pins.py check
	bash tools/ensure-chromium.sh
	touch $(TEST_STAMP)

# the Rust of rust-toolchain.toml with its components and the wasm target (a no-op once
# installed)
toolchain:
	@rustup toolchain install >/dev/null

build: $(STAMP) toolchain
	VIRTUAL_ENV=$(abspath $(VENV)) PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/maturin develop --release -q

run: build
	$(VENV)/bin/massprop props data/meshes/rocker-arm.obj

# stubtest compares _core.pyi with the built module, so lint builds first
lint: build $(TEST_STAMP)
	cargo fmt --all -- --check
	cargo clippy --locked --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --locked --workspace --no-deps -q
	$(VENV)/bin/ruff check python tests bench web/test tools
	$(VENV)/bin/ruff format --check python tests bench web/test tools
	$(VENV)/bin/mypy
	$(PY) -m mypy.stubtest massprop._core

# without make's MAKEFLAGS: make passes its jobserver only to recipes it runs as makes, so
# the doctests' rustdoc would warn that it cannot reach it
rust-test: toolchain
	MAKEFLAGS= cargo test --locked --workspace --exclude massprop-py

# the tiers: `make test-fast` is the edit-test loop (core, bindings, formats, command
# line); `make test-integration` the simulators, frameworks and browsers; `make test`
# runs lint and both, and there no test may skip (tests/conftest.py, web/test/page.test.mjs)
py-test: py-test-fast py-test-integration

py-test-fast: build $(TEST_STAMP)
	$(PY) -m pytest -q -m "not integration"

py-test-integration: build $(TEST_STAMP)
	$(PY) -m pytest -q -m integration

# the core as WebAssembly (web/dist/massprop.wasm) for the JS package in web/; the
# target is rustup's, fetched once
WASM = target/wasm32-unknown-unknown/release/massprop_wasm.wasm

web: toolchain
	cargo build --locked --release -p massprop-wasm --target wasm32-unknown-unknown
	mkdir -p web/dist
	cp $(WASM) web/dist/massprop.wasm
	node web/build.mjs

# the JS package against the Python package, bit for bit (node --test), and the page in
# headless Chromium (playwright-core from npm drives Debian's chromium); tools/node-test.sh
# fails a run in which a test skipped
WEB_FAST := test/massprop.test.mjs test/exporters.test.mjs test/types.test.mjs
WEB_INTEGRATION := test/page.test.mjs

web-test: web-test-fast web-test-integration

web/node_modules/.package-lock.json: web/package-lock.json
	cd web && npm ci --no-audit --no-fund --loglevel=error

web-test-fast: web build $(TEST_STAMP) web/node_modules/.package-lock.json
	cd web && bash ../tools/node-test.sh $(WEB_FAST)

web-test-integration: web build $(TEST_STAMP) web/node_modules/.package-lock.json
	cd web && bash ../tools/node-test.sh $(WEB_INTEGRATION)

# the three packages a user installs, into dist/: the sdist and one abi3 wheel (its
# manylinux tag checked by maturin's own auditwheel check, never renamed), the npm tarball
# and the crate; the version is Cargo.toml's [workspace.package] one, in all three
DIST := dist
VERSION = $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -1)
MANYLINUX := manylinux_2_34

dist: build web
	rm -rf $(DIST) && mkdir -p $(DIST)
	VIRTUAL_ENV=$(abspath $(VENV)) PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/maturin build \
		--release -q --auditwheel check --compatibility $(MANYLINUX) -o $(DIST)
	$(VENV)/bin/maturin sdist -o $(DIST)
	node tools/dist/npm-package.mjs $(DIST)
	cargo package --locked -q -p massprop --allow-dirty --no-verify
	cp target/package/massprop-$(VERSION).crate $(DIST)/
	@ls -l $(DIST)

# the packages installed as users install them, with no source tree and no Rust
# toolchain beside the wheel: tools/dist/dist_test.py says each step
dist-test: dist $(TEST_STAMP)
	$(PY) tools/dist/dist_test.py $(DIST)

test-fast: rust-test py-test-fast web-test-fast

test-integration: py-test-integration web-test-integration

# two steps at a time: the release builds end on one core (codegen-units = 1, the core
# crate last) and pytest runs on one, so the second core has work (make test has 20 minutes
# on 2 cores; a fresh clone took 7.5 minutes so on 2026-12-24, where one step at a time
# had taken 17-21 on the slower host of the days before). The environment is made first,
# on its own: the build and the test dependencies both install into .venv. Steps that
# build share the target directory's lock, so they wait for each other; the Python tests
# read neither web/ nor dist/. --output-sync keeps each step's output together.
test:
	$(MAKE) build $(TEST_STAMP)
	MASSPROP_REQUIRE_ALL=1 $(MAKE) -j2 --output-sync=target test-all

test-all: lint test-fast test-integration dist-test

# refreshes every pin (the newest versions pyproject.toml's ranges allow, resolved together
# in a scratch venv), then runs the suite; review `git diff pins/` and commit both. To move
# one pin instead, edit its line in pins/python.txt and run `make test`. The Rust pin is
# the channel in rust-toolchain.toml; npm's are moved by `npm install PKG@VERSION` in web/.
update-pins:
	rm -rf .venv-pins && python3 -m venv .venv-pins
	.venv-pins/bin/pip --disable-pip-version-check -q install $(call REQUIREMENTS,build lint test dist bench)
	python3 tools/pins.py freeze .venv-pins > $(PINS).new && mv $(PINS).new $(PINS)
	rm -rf .venv-pins
	$(MAKE) test

bench: build web $(TEST_STAMP) web/node_modules/.package-lock.json
	cargo bench -p massprop
	$(PY) bench/precision.py
	$(PY) bench/batch.py
	$(PY) bench/gradients.py
	$(PY) bench/error_bounds.py
	$(PIP) install -c $(PINS) $(call REQUIREMENTS,bench)
	$(PY) bench/compare.py
	$(PY) bench/many_parts.py
	$(PY) bench/step.py
	$(PY) bench/targets.py
	node bench/browser.mjs

# the open benchmark (bench/corpus/README.md) over the corpora cloned under CORPORA at
# the commits of bench/corpus/manifest.toml (docs/benchmark.md ends with the clone
# commands); it writes docs/benchmark.md, its plot and its CSV
CORPORA ?= corpora
bench-corpus: build $(TEST_STAMP)
	$(PIP) install -c $(PINS) $(call REQUIREMENTS,bench)
	$(PY) bench/corpus/run.py --root $(CORPORA) --out docs

# the readers on random and mutated bytes for longer, under a 4 GiB address-space cap
# (a reader that tried to allocate without bound fails here); FUZZ_CASES=N to set the
# number of cases per reader test
fuzz:
	ulimit -v 4194304 && FUZZ_CASES=$${FUZZ_CASES:-20000} cargo test --release -p massprop --test integration -- readers:: hostile::

clean:
	rm -rf target $(VENV) web/node_modules
