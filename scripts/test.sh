#!/usr/bin/env bash
# Installs goalmine with its test extras (editable, release build) and runs every
# test: crate boundaries, Rust lints (clippy) and tests (cargo test), the stubs and types (mypy), Python (pytest).
source "$(dirname "${BASH_SOURCE[0]}")/_env.sh"

echo "==> pip install -e .[test]"
python -m pip install --quiet -e '.[test]'

echo "==> crate boundaries"
bash scripts/check_boundaries.sh

echo "==> cargo clippy (warnings are errors)"
cargo clippy --workspace --all-targets --quiet -- -D warnings

echo "==> cargo test (all crates but the cdylib goalmine-py, which cannot link a test binary)"
cargo test --workspace --exclude goalmine-py

echo "==> acceptance, in release: matches look like soccer (100 mid matches), the strongest beats the weakest"
cargo test --release -p goalmine-play --test it -- --ignored

echo "==> libgoalmine from C and C++ (static and shared, under valgrind)"
bash scripts/test_capi.sh

echo "==> stubs and types"
python -m mypy.stubtest goalmine._core
python -m mypy

echo "==> pytest"
python -m pytest "$@"
