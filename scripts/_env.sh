# Sourced by the other scripts: cd to the repo root and make sure a Python >= 3.11
# environment is active. Uses the active virtualenv/conda env if there is one,
# otherwise creates (once) and activates ./.venv.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if [[ -z "${VIRTUAL_ENV:-}" && -z "${CONDA_PREFIX:-}" ]]; then
    if [[ ! -x .venv/bin/pip ]]; then
        py="${GOALMINE_PYTHON:-$(command -v python3.11 || command -v python3)}"
        echo "==> creating .venv with $py"
        if ! "$py" -m venv .venv; then
            # e.g. Debian without python3-venv: install into the current interpreter instead
            echo "==> could not create .venv; using $py directly" >&2
            rm -rf .venv
        fi
    fi
    if [[ -x .venv/bin/pip ]]; then
        # shellcheck disable=SC1091
        source .venv/bin/activate
    else
        python() { "${py:-python3}" "$@"; }
    fi
fi

python - <<'PY'
import sys
if sys.version_info < (3, 11):
    sys.exit(f"goalmine needs Python >= 3.11, this is {sys.version.split()[0]} ({sys.executable})")
PY
command -v cargo >/dev/null || { echo "goalmine needs a Rust toolchain (cargo) on PATH" >&2; exit 1; }
python -m pip install --quiet --upgrade pip
