#!/usr/bin/env bash
# expect.sh RC REGEX [--file PATH] -- COMMAND...: runs COMMAND, passes when it exits RC, its stdout+stderr
# match REGEX (grep -E), and PATH (when given) exists afterwards: it is removed first, so a file an earlier run
# left behind never passes for this run's.
set -u
want_rc=$1 regex=$2
shift 2
want_file=
if [ "$1" = --file ]; then want_file=$2; shift 2; fi
[ "$1" = -- ] && shift
[ -n "$want_file" ] && rm -f -- "$want_file"
out=$("$@" 2>&1)
rc=$?
status=0
if [ "$rc" -ne "$want_rc" ]; then echo "exit status $rc, expected $want_rc"; status=1; fi
if ! grep -Eq -- "$regex" <<<"$out"; then echo "output does not match: $regex"; status=1; fi
if [ -n "$want_file" ] && [ ! -f "$want_file" ]; then echo "missing file: $want_file"; status=1; fi
if [ $status -ne 0 ]; then echo "--- output of: $*"; echo "$out"; fi
exit $status
