#!/usr/bin/env bash
# Autosave in the real window (Xvfb, lavapipe, validation on): a scripted window session makes keyframes with
# --autosave 1 and is killed with SIGKILL once an autosave exists. The autosave then holds exactly the
# keyframes a headless run of the same edits writes with w; the next start says an autosave is waiting;
# --recover loads it and w writes it into the file (the autosave goes); a clean quit removes the autosave too.
set -u
keyframer=$1
rm -rf autosave && mkdir autosave && cd autosave || exit 1
app=""
. "$(dirname "$0")/xvfb.sh"
cleanup() { [ -n "$app" ] && kill -9 "$app" 2>/dev/null; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null; wait 2>/dev/null; }
trap cleanup EXIT
start_xvfb || exit 1
fail=0

edits='key n
drag right 100 100 140 120
key n
drag left 200 200 260 180
key n
key c'
# The same edits headless, written with w: what the autosave must hold, byte for byte.
{ echo "$edits"; echo "key w"; } >expected.kfs
"$keyframer" --headless --script expected.kfs expected.json >expected.log 2>&1 || { echo "headless run failed"; cat expected.log; exit 1; }

# In the window: the edits, then a long run of frames (each line presents one) during which autosaves happen.
{ echo "$edits"; for _ in $(seq 20000); do echo "tick"; done; } >session.kfs
"$keyframer" --script session.kfs --autosave 1 anim.json >app.log 2>&1 &
app=$!
for _ in $(seq 200); do [ -f anim.autosave.json ] && break; sleep 0.1; done
[ -f anim.autosave.json ] || { echo "no autosave within 20 s"; cat app.log; exit 1; }
sleep 0.2  # the line that says so follows the rename
kill -9 "$app"
wait "$app" 2>/dev/null
app=""
cmp -s anim.autosave.json expected.json || { echo "the autosave differs from the keyframes it had"; fail=1; }
grep -q "^autosave: 3 keyframes kept in anim.autosave.json$" app.log || { echo "the window did not say it autosaved"; fail=1; }
[ ! -f anim.json ] || { echo "anim.json was written without w"; fail=1; }
[ -z "$(ls ./*.tmp.* 2>/dev/null)" ] || { echo "a temporary file was left"; fail=1; }

# The next start says so, and loads nothing by itself.
printf 'pose start.json\n' >start.kfs
"$keyframer" --headless --script start.kfs anim.json >next.log 2>&1
grep -q "^autosave: anim.autosave.json holds changes newer than anim.json; start with --recover" next.log ||
  { echo "the next start did not report the autosave"; cat next.log; fail=1; }
# --recover loads it; w writes it into the file and removes the autosave.
printf 'key w\n' >recover.kfs
"$keyframer" --headless --recover --script recover.kfs anim.json >recover.log 2>&1
cmp -s anim.json expected.json || { echo "--recover then w did not give the autosaved keyframes"; cat recover.log; fail=1; }
[ ! -f anim.autosave.json ] || { echo "w left the autosave"; fail=1; }

# A clean quit (esc, esc) in the window removes the autosave it made.
{ echo "$edits"; for _ in $(seq 600); do echo "tick"; done; echo "key esc"; echo "key esc"; } >quit.kfs
timeout 120 "$keyframer" --script quit.kfs --autosave 1 quit.json >quit.log 2>&1
rc=$?
[ "$rc" -eq 0 ] || { echo "the quitting session: exit status $rc"; cat quit.log; fail=1; }
grep -q "^quit$" quit.log || { echo "the quitting session did not quit"; fail=1; }
grep -q "^autosave: 3 keyframes kept in quit.autosave.json$" quit.log || { echo "the quitting session never autosaved"; fail=1; }
[ ! -f quit.autosave.json ] || { echo "a clean quit left the autosave"; fail=1; }
if grep -q "validation error" app.log quit.log; then echo "validation errors"; fail=1; fi
[ $fail -eq 0 ] && echo "autosave: killed after an autosave, every keyframe came back"
exit $fail
