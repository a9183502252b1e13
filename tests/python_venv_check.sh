#!/usr/bin/env bash
# The Python module as a user installs it: a fresh `python3 -m venv --system-site-packages`, the
# one documented command (scripts/install-python), then `import sandpile` from elsewhere and the
# module's tests with that environment's interpreter. Usage: tests/python_venv_check.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
# shellcheck disable=SC1091
source "$work/venv/bin/activate"
"$root/scripts/install-python"
cd "$work"
python3 -c "import sandpile, sys; assert sandpile.__file__.startswith(sys.prefix), sandpile.__file__; print('import sandpile:', sandpile.__file__)"
SANDPILE_CLI="$root/build/sandpile" SANDPILE_SOURCE_DIR="$root" OMP_NUM_THREADS=1 \
  python3 -m pytest -q -p no:cacheprovider "$root/python/tests"
