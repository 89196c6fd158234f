# Sourced by the verification scripts: the plots need Debian's matplotlib
# (the system python3, not a pyenv one).
if ! dpkg -s python3-matplotlib >/dev/null 2>&1; then
  apt-get update -q && apt-get install -y -q --no-install-recommends python3-matplotlib
fi
