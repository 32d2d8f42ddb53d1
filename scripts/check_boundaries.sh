#!/usr/bin/env bash
# The crate boundaries of STYLE.md, checked with cargo tree: only goalmine-py
# uses pyo3, and shot mining never depends on the engine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

fail=0
deps() { cargo tree -q -p "$1" -e normal --prefix none | awk '{print $1}' | sort -u; }
for manifest in crates/*/Cargo.toml; do
    pkg=$(sed -n 's/^name *= *"\(.*\)"/\1/p' "$manifest" | head -1)
    [[ "$pkg" == goalmine-py ]] && continue
    if deps "$pkg" | grep -qx pyo3; then
        echo "boundary: $pkg depends on pyo3 (only goalmine-py may)" >&2; fail=1
    fi
done
if [[ -f crates/mining/Cargo.toml ]] && deps goalmine-mining | grep -qx goalmine-engine; then
    echo "boundary: goalmine-mining depends on goalmine-engine" >&2; fail=1
fi
exit "$fail"
