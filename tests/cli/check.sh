# Shared by the CLI test scripts (sourced): a temporary directory removed on exit, and
# `check NAME COMMAND...`, which counts passes and failures; `finish` prints them and sets the status.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $name"; fi
}
finish() {
  echo "$passed passed, $failed failed"
  test $failed -eq 0
}
