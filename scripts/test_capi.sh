#!/usr/bin/env bash
# libgoalmine from C and C++: builds the static and the shared library with
# cargo, writes the parity fixtures (the Rust parity test), builds the C99 and
# C++17 test programs against each library kind with -Wall -Werror, and runs
# them, under valgrind when it is installed (0 errors, 0 leaks).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
target="${CARGO_TARGET_DIR:-$PWD/target}"
crate=crates/capi
out="$target/capi-c"
mkdir -p "$out/scratch"

echo "==> cargo build -p goalmine-capi (libgoalmine.a, libgoalmine.so)"
cargo build --quiet -p goalmine-capi
lib="$target/debug"
echo "==> fixtures: cargo test -p goalmine-capi --test parity"
cargo test --quiet -p goalmine-capi --test parity
cases="$target/tmp/capi-fixtures/cases.txt"
test -s "$cases" || { echo "the parity test wrote no $cases" >&2; exit 1; }

cflags=(-Wall -Wextra -Werror -I"$crate/include" -I"$crate/tests/c" -g)
# The static library needs what the Rust standard library links.
static_libs=("$lib/libgoalmine.a" -lpthread -ldl -lm)
shared_libs=(-L"$lib" -lgoalmine -Wl,-rpath,"$lib" -lm)
echo "==> gcc -std=c99 / g++ -std=c++17, static and shared"
gcc -std=c99 -pedantic "${cflags[@]}" "$crate/tests/c/test_goalmine.c" "${static_libs[@]}" -o "$out/test_c_static"
gcc -std=c99 -pedantic "${cflags[@]}" "$crate/tests/c/test_goalmine.c" "${shared_libs[@]}" -o "$out/test_c_shared"
g++ -std=c++17 "${cflags[@]}" "$crate/tests/c/test_goalmine.cpp" "${static_libs[@]}" -o "$out/test_cpp_static"
g++ -std=c++17 "${cflags[@]}" "$crate/tests/c/test_goalmine.cpp" "${shared_libs[@]}" -o "$out/test_cpp_shared"
# The C timing program (BENCHMARKS.md times it against the release library); here it must build and run.
gcc -std=c99 "${cflags[@]}" "$crate/tests/c/bench_goalmine.c" "${static_libs[@]}" -o "$out/bench_goalmine"
"$out/bench_goalmine" "$cases" "$PWD/crates/model/tests/fixtures" 1 >/dev/null

run=()
if command -v valgrind >/dev/null; then
    # Definite and possible leaks are errors; what the Rust runtime keeps
    # until exit (thread-local buffers, the feature-name table) is "still reachable".
    run=(valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,possible --show-leak-kinds=definite,possible)
else
    echo "(valgrind not installed: the programs run without it)"
fi
models="$PWD/crates/model/tests/fixtures"
for prog in test_c_static test_c_shared test_cpp_static test_cpp_shared; do
    echo "==> ${run[0]:-} $prog"
    "${run[@]}" "$out/$prog" "$cases" "$models" "$out/scratch"
done
