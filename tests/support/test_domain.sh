# Sourced by shell tests and bench scripts: a DDS domain of the caller's own (1..230, never the default 0), so
# parallel tests, bench runs and a running demo never meet. It takes the first domain whose lock file this shell
# can flock and holds it on fd 9 until the shell exits; tests/support/test_domain.hpp takes the same locks.
# Sets $domain, or prints why not and returns 1.
acquire_test_domain() {
  domain=""
  local i d
  for i in $(seq 0 229); do
    d=$((1 + ($$ + i) % 230))
    exec 9>"/tmp/ildvs-test-dds-domain-$d.lock"
    if flock -n 9; then
      domain=$d
      return 0
    fi
    exec 9>&-
  done
  echo "all 230 test DDS domains are in use (/tmp/ildvs-test-dds-domain-*.lock)" >&2
  return 1
}
