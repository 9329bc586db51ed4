#!/bin/sh
# `cmake --install` into a fresh prefix, then the installed binary's `eval --report` and
# `run --report` from a folder outside the source tree, with SA_SOURCE_DIR unset: the binary finds
# configs/, models/ and the report scripts in <prefix>/share/skillagents (common/config.h
# SourceDir()). The source tree must go untouched: no path the commands print names it, and where
# strace works, no file the commands (and the Python they start) open or stat lies in it.
#   install_test.sh CMAKE BUILD_DIR SOURCE_DIR trace|notrace
set -eu
cmake=$1 build=$2 src=$3 want_trace=${4:-trace}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 ||
  { cat "$tmp/install.log"; echo "install_test: cmake --install failed"; exit 1; }
share=$prefix/share/skillagents
for f in bin/skillagent share/skillagents/scripts/report.py share/skillagents/scripts/run_report.py \
         share/skillagents/configs/envs/pr_pr.yaml share/skillagents/models/policies/pr_pr.h5 \
         share/skillagents/models/hands/compliant_hand.xml; do
  test -e "$prefix/$f" || { echo "install_test: $prefix/$f not installed"; exit 1; }
done
unset SA_SOURCE_DIR
mkdir "$tmp/work"
cd "$tmp/work"
sa=$prefix/bin/skillagent
trace=
if [ "$want_trace" = trace ] && strace -f -qq -e trace=%file -o /dev/null /bin/true 2>/dev/null; then
  trace="strace -f -qq -e trace=%file -ff -o $tmp/trace"
fi
$trace "$sa" eval --env "$share/configs/envs/pr_pr.yaml" --controller classical --episodes 2 --threads 1 \
  --report "$tmp/r" >"$tmp/eval.log" 2>&1 ||
  { cat "$tmp/eval.log"; echo "install_test: installed eval --report failed"; exit 1; }
test -s "$tmp/r/index.html" || { cat "$tmp/eval.log"; echo "install_test: no $tmp/r/index.html"; exit 1; }
# run reads models/policies, configs/envs and the hand's MJCF by default, all from the prefix.
$trace "$sa" run --task "$share/configs/tasks/drawer.yaml" --robot "$share/configs/robots/ur5e.yaml" \
  --nominal --trials 1 --threads 1 --report "$tmp/r2" >"$tmp/run.log" 2>&1 ||
  { cat "$tmp/run.log"; echo "install_test: installed run --report failed"; exit 1; }
test -s "$tmp/r2/index.html" || { cat "$tmp/run.log"; echo "install_test: no $tmp/r2/index.html"; exit 1; }
# Nothing the commands printed names the source tree.
if grep -F "$src/" "$tmp/eval.log" "$tmp/run.log"; then
  echo "install_test: the installed binary used the source tree $src"; exit 1
fi
if [ -n "$trace" ] && grep -hF "\"$src/" "$tmp"/trace* | head -5 | grep .; then
  echo "install_test: the installed binary opened files in the source tree $src"; exit 1
fi
echo "install_test: eval and run reports from $prefix"
