# The shell tests' harness (sourced): each check counts, a failure prints
# why. expect runs a command under ${EXPECT_TIMEOUT:-600} seconds, so a
# hang fails the check instead of the suite.
fails=0
checks=0
ok() { checks=$((checks + 1)); }
bad() { checks=$((checks + 1)); fails=$((fails + 1)); echo "FAIL: $*" >&2; }

# expect CODE NEEDLE -- command...: exit code, one-line stderr containing NEEDLE
expect() {
  local code=$1 needle=$2
  shift 3
  local err rc
  err=$(timeout "${EXPECT_TIMEOUT:-600}" "$@" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne "$code" ]; then bad "$* -> exit $rc, expected $code ($err)"; return; fi
  if [ -n "$needle" ] && ! grep -qF -- "$needle" <<<"$err"; then bad "$* -> '$err' lacks '$needle'"; return; fi
  if [ "$code" -ne 0 ] && [ "$(printf '%s\n' "$err" | grep -c .)" -ne 1 ]; then bad "$* -> not one line: $err"; return; fi
  ok
}

# check_report NAME: the summary line, and the exit status
check_report() {
  echo "$1: $checks checks, $fails failed"
  [ "$fails" -eq 0 ]
}
