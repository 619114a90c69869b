#!/usr/bin/env bash
# The layers of the code, as the folders say them: each folder includes only its own headers
# and those of the folders below it, and the walker's libraries none of the libraries they must
# not need (the MPC: Eigen and the standard library only). Prints each include that breaks a
# rule, with its file and line, and exits 1 if there is any.
set -uo pipefail
cd "${1:-$(dirname "$0")/..}"
bad=0
# folder, the project folders it may include from, the system headers it must not include
check() {
  local dir=$1 allowed=$2 banned=$3
  while IFS=: read -r file line text; do
    inc=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"$text")
    ok=0
    for a in $allowed; do [[ $inc == "$a"/* ]] && ok=1; done
    if ((!ok)); then echo "$file:$line: $dir/ may include only from: $allowed (not $inc)"; bad=1; fi
  done < <(grep -n '#include "' -r "$dir" --include='*.h' --include='*.cc')
  if [[ -n $banned ]]; then
    while IFS= read -r hit; do
      echo "$hit: $dir/ must not include that library"; bad=1
    done < <(grep -nE "#include <($banned)" -r "$dir" --include='*.h' --include='*.cc')
  fi
}
gfx='opencv|GL/|EGL/|GLES|BulletDynamics|BulletCollision|btBullet'
check walker/mpc     "walker/mpc"                                  "yaml-cpp|urdf|assimp|nlohmann|LinearMath|$gfx"
check walker/robot   "walker/mpc walker/robot"                     "$gfx"
check walker/control "walker/mpc walker/robot walker/control"      "yaml-cpp|assimp|LinearMath|$gfx"
check physics        "walker/mpc walker/robot physics"             "opencv|GL/|EGL/|yaml-cpp"
check sim            "walker physics sim"                          "opencv|GL/|EGL/|yaml-cpp"
check telemetry      "walker physics sim telemetry"                "yaml-cpp"
check vision         "vision"                                      "yaml-cpp|urdf|assimp|nlohmann|GL/|EGL/|GLES|Bullet|btBullet"
check app            "walker physics sim telemetry vision app"     ""
# OpenCV's codecs, video and window libraries only in the module loaded when asked for
# (telemetry/media.h): linked into walksim they cost a fifth of a second at every start
while IFS= read -r hit; do
  echo "$hit: only telemetry/media/ may include OpenCV's imgcodecs, videoio or highgui"; bad=1
done < <(grep -nE '#include <opencv2/(imgcodecs|videoio|highgui)' -r walker physics sim telemetry app \
           --include='*.h' --include='*.cc' | grep -v '^telemetry/media/')
exit $bad
