#!/bin/sh
# Peer comparison of `amdm solve` (see peers.py): installs python-flint and
# mpmath with pip into a virtual environment under target/, then times amdm,
# the exact series (python-flint) and shooting (mpmath) at the given digits
# (default 20 100 300), CSV on stdout.  Optional, not run in CI.
# Usage: benches/peers/run.sh [DIGITS ...]
# Environment: AMDM (binary, default target/release/amdm), PEER_TIMEOUT
# (seconds per peer run, default 600), PEERS_VENV (default target/peers-venv).
set -e
here=$(dirname "$0")
venv=${PEERS_VENV:-target/peers-venv}
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv" || { echo "peers: cannot create a virtual environment at $venv (python3 -m venv)" >&2; exit 1; }
fi
if ! "$venv/bin/python" -c "import flint, mpmath" 2>/dev/null; then
  if ! "$venv/bin/python" -m pip install --quiet python-flint mpmath >&2; then
    echo "peers: pip could not install python-flint and mpmath (is the package index reachable?)" >&2
    exit 1
  fi
fi
[ -x "${AMDM:-target/release/amdm}" ] || { echo "peers: no amdm binary at ${AMDM:-target/release/amdm} (cargo build --release)" >&2; exit 1; }
exec "$venv/bin/python" "$here/peers.py" "$@"
