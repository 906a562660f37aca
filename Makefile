# make run: build and install into .venv, then compute the mass properties of an example.
# make test: everything CI checks (format, lints, types, Rust and Python tests).
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip --disable-pip-version-check -q
STAMP := $(VENV)/.deps-stamp
TEST_STAMP := $(VENV)/.test-deps-stamp

.PHONY: web web-test run test build lint rust-test py-test bench fuzz clean

$(STAMP): pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PIP) install "maturin>=1.7,<2" "numpy>=1.22" "ruff>=0.5" "mypy>=1.10"
	touch $(STAMP)

# the simulators that check the URDF and MJCF output and the doctor's verdicts (MuJoCo,
# PyBullet, Drake), pxr for USD stages, JAX and PyTorch for massprop.jax and massprop.torch,
# mpmath for the exact eigenproblem of the error-bound tests, the Dask and Parquet of
# batch runs, matplotlib for pictures and Chromium for the HTML report are test
# dependencies
$(TEST_STAMP): $(STAMP) pyproject.toml
	$(PIP) install "pytest>=7" "hypothesis>=6" "mpmath>=1.3" "mujoco>=3.2" "pybullet>=3.2" "drake>=1.30" "usd-core>=24.5" "jax>=0.4.30" "torch>=2.2" \
		"dask[distributed]>=2024.1" "pyarrow>=14" "matplotlib>=3.6"
	bash tools/ensure-chromium.sh
	touch $(TEST_STAMP)

build: $(STAMP)
	VIRTUAL_ENV=$(abspath $(VENV)) PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/maturin develop --release -q

run: build
	$(VENV)/bin/massprop props data/meshes/rocker-arm.obj

# stubtest compares _core.pyi with the built module, so lint builds first
lint: build $(TEST_STAMP)
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps -q
	$(VENV)/bin/ruff check python tests bench web/test
	$(VENV)/bin/ruff format --check python tests bench web/test
	$(VENV)/bin/mypy
	$(PY) -m mypy.stubtest massprop._core

rust-test:
	cargo test --workspace --exclude massprop-py

py-test: build $(TEST_STAMP)
	$(PY) -m pytest -q

# the core as WebAssembly (web/dist/massprop.wasm) for the JS package in web/; the
# target is rustup's, fetched once
WASM = target/wasm32-unknown-unknown/release/massprop_wasm.wasm

web:
	rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
	cargo build --release -p massprop-wasm --target wasm32-unknown-unknown
	mkdir -p web/dist
	cp $(WASM) web/dist/massprop.wasm
	node web/build.mjs

# the JS package against the Python package, bit for bit (node --test), and the page in
# headless Chromium (playwright-core from npm drives Debian's chromium)
web-test: web build $(TEST_STAMP)
	cd web && npm ci --no-audit --no-fund --loglevel=error
	cd web && node --test test/

test: lint rust-test py-test web-test

bench: build web $(TEST_STAMP)
	cargo bench -p massprop
	$(PY) bench/precision.py
	$(PY) bench/batch.py
	$(PY) bench/gradients.py
	$(PY) bench/error_bounds.py
	$(PIP) install -q trimesh numpy-stl libigl manifold3d drake mujoco meshio plyfile
	$(PY) bench/compare.py
	$(PY) bench/targets.py
	cd web && npm ci --no-audit --no-fund --loglevel=error
	node bench/browser.mjs

# the readers on random and mutated bytes for longer, under a 4 GiB address-space cap
# (a reader that tried to allocate without bound fails here); FUZZ_CASES=N to set the
# number of cases per reader test
fuzz:
	ulimit -v 4194304 && FUZZ_CASES=$${FUZZ_CASES:-20000} cargo test --release -p massprop --test readers --test hostile

clean:
	rm -rf target $(VENV)
