#!/usr/bin/env bash
# roslaunch's env-loader for <machine> tags (launch/split_landing.launch): sets up this package's
# workspace on the machine it runs on, then runs the command roslaunch gives it.
here="$(cd "$(dirname "$(readlink -f "$0")")" && pwd)"
for setup in "$here/../../../devel/setup.bash" "$here/../../devel/setup.bash" \
             "$here/../.build/devel/setup.bash" "$here/../../../setup.bash"; do
  if [ -f "$setup" ]; then
    # shellcheck disable=SC1090
    source "$setup"
    break
  fi
done
export PATH="/usr/bin:$PATH"
exec "$@"
