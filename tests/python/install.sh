#!/usr/bin/env bash
# install.sh BUILD_DIR WORK_DIR SITE_DIR PYTHON: installs the python component under DESTDIR=WORK_DIR
# and imports the installed module (not the build tree's) with its stubs beside it.
set -euo pipefail
build=$1 work=$2 site=$3 python=$4
rm -rf "$work"
case "$site" in /*) ;; *) site=$(grep -m1 '^CMAKE_INSTALL_PREFIX:' "$build/CMakeCache.txt" | cut -d= -f2)/$site ;; esac
DESTDIR="$work" cmake --install "$build" --component python >/dev/null
test -f "$work$site/incontact.pyi" || { echo "no incontact.pyi in $work$site"; exit 1; }
cd "$work"
PYTHONPATH="$work$site" "$python" -c "
import incontact, sys
assert incontact.__file__.startswith('$work'), incontact.__file__
print('installed', incontact.__file__, 'MAX_STATES', incontact.MAX_STATES)"
