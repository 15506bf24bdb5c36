#!/usr/bin/env bash
# Every program answers a wrong option the same way: exit status 2, the line "PROGRAM: unknown option --bogus",
# then its own usage ("usage: PROGRAM ..."); and --help prints that usage on stdout with status 0.
# usage: wrong_option_test.sh BUILD_DIR
set -u
build=$1
status=0
for program in keyframer keyframer-render keyframer-gltf keyframer-import keyframer-diff keyframer-compare \
  keyframer-soak keyframer-imgdiff keyframer-bench; do
  out=$("$build/$program" --bogus 2>&1 >/dev/null)
  rc=$?
  first=$(sed -n 1p <<<"$out") second=$(sed -n 2p <<<"$out")
  if [ "$rc" -ne 2 ] || [ "$first" != "$program: unknown option --bogus" ] || [[ "$second" != "usage: $program "* ]]; then
    echo "FAIL: $program --bogus: exit status $rc, output:"
    echo "$out"
    status=1
  fi
  help=$("$build/$program" --help 2>/dev/null)
  rc=$?
  if [ "$rc" -ne 0 ] || [[ "$help" != "usage: $program "* ]]; then
    echo "FAIL: $program --help: exit status $rc, stdout: $help"
    status=1
  fi
done
[ $status -eq 0 ] && echo "every program: --bogus exits 2 with its usage, --help exits 0"
exit $status
