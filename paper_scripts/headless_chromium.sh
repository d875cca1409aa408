# Sourced by the report scripts: headless_chromium ARGS... runs Debian's
# chromium headless, offline and without a profile (a fresh user-data-dir,
# removed afterwards), with its log on stderr filtered of the D-Bus noise a
# machine without a session bus produces (and of the Debian launcher's
# /dev/shm size check, which --disable-dev-shm-usage makes moot).
headless_chromium() {
  local exe
  exe=$(command -v chromium || command -v chromium-browser || true)
  if [ -z "$exe" ]; then
    echo "headless_chromium: chromium not found: install it (make deps)" >&2
    return 127
  fi
  local profile rc=0
  profile=$(mktemp -d "${TMPDIR:-/tmp}/cdrheo-chromium.XXXXXX")
  "$exe" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --disable-dev-shm-usage --user-data-dir="$profile" "$@" \
    2> >(grep -v -e 'dbus' -e 'DBus' -e 'unexpected operator' >&2) || rc=$?
  rm -rf "$profile"
  return $rc
}
