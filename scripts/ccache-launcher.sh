# Sourced by the build scripts: sets `launcher` to CMake's compiler-launcher option when ccache is
# installed (scripts/setup.sh installs it), else to nothing. Paths are hashed relative to the
# source root $1, so a fresh clone in any directory hits what another clone compiled: that is
# most of what keeps a CI run on a clean clone short.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$1} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
fi
