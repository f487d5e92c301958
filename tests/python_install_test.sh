#!/usr/bin/env bash
# `cmake --install` puts the Python package where Debian's python3 finds it:
# PREFIX/INSTALL_DIR, lib/python3.X/dist-packages (for the default prefix
# /usr/local that is on python3's sys.path; here a temporary prefix, so
# PYTHONPATH names it).  Then `import mtmr` works from an unrelated folder.
#
#   tests/python_install_test.sh BUILD_DIR SOURCE_DIR PYTHON INSTALL_DIR
set -euo pipefail
build=$1
source=$2
python=$3
install_dir=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" --component mtmr_python >/dev/null
site="$work/prefix/$install_dir"
test -f "$site/mtmr/__init__.py"
test -f "$site/mtmr/__init__.pyi"
test -f "$site/mtmr/py.typed"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
# The default prefix's folder is on Debian python3's own path.
"$python" -c "import sys; assert '/usr/local/$install_dir' in sys.path, sys.path"
PYTHONPATH="$site" "$python" - "$source/data/scenarios/fig1_obstacle.yaml" "$site" <<'PY'
import sys
import mtmr
assert mtmr.__file__.startswith(sys.argv[2]), mtmr.__file__
s = mtmr.load_scenario(sys.argv[1])
assert mtmr.check(s).compatible
assert mtmr.realize(s).realized
print("python_install_test: import mtmr from", mtmr.__file__)
PY
