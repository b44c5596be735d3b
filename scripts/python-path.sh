#!/usr/bin/env bash
# Makes `import mmocap` work for the system python3 without installing anything into it: writes mmocap.pth into
# the user's site-packages, pointing at BUILD_DIR/python (where the build puts the package). Run again after
# moving the build folder; remove the .pth file to undo.
# Usage: scripts/python-path.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$(cd "${1:-$root/build}" && pwd)"
python=/usr/bin/python3  # Debian's, with its numpy (a python3 first on PATH may be a pyenv without it)
[ -x "$python" ] || python=python3
if [ ! -f "$build_dir/python/mmocap/__init__.py" ]; then
  echo "python-path: $build_dir/python/mmocap is not built (configure with -DMMOCAP_BUILD_PYTHON=ON)" >&2
  exit 1
fi
site="$("$python" -m site --user-site)"
mkdir -p "$site"
echo "$build_dir/python" > "$site/mmocap.pth"
"$python" -c "import mmocap; print('python-path: import mmocap works (' + mmocap.__file__ + ')')"
